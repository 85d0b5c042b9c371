/*
 * A program that calls a GL 1.x function the reference backend does not
 * implement (textures are not the lecture's): it builds, runs on Mesa, and
 * on the reference it stops with one line naming the call
 * (tests/test_cli.cpp, CliReference).
 */
#include <lightlab/glut.h>

void display(void)
{
    static const GLubyte texel[4] = {255, 0, 0, 255};
    glClear(GL_COLOR_BUFFER_BIT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitWindowSize(32, 32);
    glutCreateWindow("uses glTexImage2D");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
