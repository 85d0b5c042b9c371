/*
 * A program that calls a GL function lightlab does not provide: glGenBuffers
 * is GL 1.5, and lightlab's GL is 1.0 to 1.3 (with GL 1.4's glWindowPos*).
 * It must not build: lightlab programs never link libGL, so the call cannot
 * resolve to anything and the linker names it (tests/CMakeLists.txt checks
 * the message).
 */
#define GL_GLEXT_PROTOTYPES 1
#include <lightlab/glut.h>
#include <GL/glext.h>

void display(void)
{
    GLuint buffer;
    glGenBuffers(1, &buffer);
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
