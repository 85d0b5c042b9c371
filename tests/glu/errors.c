/*
 * glu-errors: gluErrorString for every GL error, GLU's own, and codes
 * around them, one line each. Built twice: with libGLU (glu-errors-libglu)
 * and with lightlab (glu-errors); tests/test_geometry.cpp compares the two
 * outputs line for line. No context is needed: gluErrorString is a table.
 */
#ifdef LIGHTLAB
#include <lightlab/glut.h>
#else
#include <GL/glu.h>
#endif
#include <stdio.h>

static void show(GLenum code)
{
    const GLubyte *s = gluErrorString(code);
    printf("%u: %s\n", code, s ? (const char *)s : "(null)");
}

int main(void)
{
    GLenum c;
    for (c = 0x0500; c <= 0x0508; c++) show(c);
    show(0);
    show(0x8031);
    show(0x8065);
    for (c = 100895; c <= 100910; c++) show(c);
    show(0xFFFFFFFFu);
    return 0;
}
