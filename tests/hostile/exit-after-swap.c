/* A display callback that swaps and then ends the program: the frame was
 * shown, so the image is written and the exit status is the program's. */
#include <lightlab/glut.h>
#include <stdlib.h>

void display(void)
{
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    glutSwapBuffers();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("exit after swap");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
