/* A forgotten glEnd: GL leaves the primitive pending and cannot read the
 * frame back; lightlab ends the primitive to read it, and warns. The exit
 * must not crash (tests/test_robust.cpp, window-warnings.sh). */
#include <lightlab/glut.h>

void display(void)
{
    glClearColor(0.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("missing glEnd");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
