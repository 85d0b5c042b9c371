/*
 * A program that calls a GL function lightlab does not provide. It must not
 * build: lightlab programs never link libGL, so the call cannot resolve to
 * anything and the linker names it (tests/CMakeLists.txt checks the message).
 */
#include <lightlab/glut.h>

void display(void)
{
    static const GLubyte texel[4] = {255, 0, 0, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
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
