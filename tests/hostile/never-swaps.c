/* A display callback that draws and returns without glutSwapBuffers (or,
 * with "single" as its argument, a GLUT_SINGLE window and no glFlush):
 * freeglut's window would show nothing of it. lightlab writes the frame it
 * drew and says so once, as a warning (--quiet silences it). */
#include <lightlab/glut.h>
#include <string.h>

static void display(void)
{
    glClearColor(0.2f, 0.3f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.2f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | (argc > 1 && strcmp(argv[1], "single") == 0 ? GLUT_SINGLE : GLUT_DOUBLE));
    glutInitWindowSize(64, 64);
    glutCreateWindow("never swaps");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
