/*
 * A program written on macOS: Apple's GLUT has glutCheckLoop (one pass of
 * the event loop), which freeglut does not, so lightlab, which has all of
 * freeglut 3.4's calls, does not either. The program declares it as Apple's
 * <GLUT/glut.h> does. It must not build, and lightlab's sentence must say
 * that the call is not freeglut's (tests/CMakeLists.txt checks the message).
 */
#include <GL/freeglut.h>

void glutCheckLoop(void);

static void display(void)
{
    glutSolidTeapot(1.0);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("missing");
    glutDisplayFunc(display);
    for (int frame = 0; frame < 10; frame++)
        glutCheckLoop();
    return 0;
}
