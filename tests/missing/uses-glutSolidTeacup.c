/*
 * A program that calls a freeglut solid lightlab does not have yet: the
 * teacup. It must not build, and lightlab's sentence must say which GLUT
 * calls lightlab has (tests/CMakeLists.txt checks the message).
 */
#include <GL/freeglut.h>

void display(void)
{
    glutSolidTeacup(1.0);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("missing");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
