/*
 * glViewport with huge, negative and out-of-range origins and sizes: what
 * GL_VIEWPORT reads back, and what is drawn.
 */
#include "probe.h"
static void vp(const char *tag, GLint x, GLint y, GLsizei w, GLsizei h) {
    clear_all();
    glViewport(x, y, w, h);
    GLenum e = glGetError();
    GLint v[4] = {-7, -7, -7, -7};
    glGetIntegerv(GL_VIEWPORT, v);
    GLfloat fv[4] = {-7, -7, -7, -7};
    glGetFloatv(GL_VIEWPORT, fv);
    printf("%s: glViewport err=0x%04X GL_VIEWPORT int=(%d,%d,%d,%d) float=(%.1f,%.1f,%.1f,%.1f)\n", tag, e, v[0], v[1], v[2], v[3],
           fv[0], fv[1], fv[2], fv[3]);
    tri();
    summary(tag);
}
void display(void) {
    GLint dims[2] = {-1, -1};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    GLfloat bounds[2] = {-1, -1};
    glGetFloatv(0x825D /* GL_VIEWPORT_BOUNDS_RANGE */, bounds);
    GLenum e = glGetError();
    printf("MAX_VIEWPORT_DIMS=(%d,%d) VIEWPORT_BOUNDS_RANGE=(%g,%g) err=0x%04X\n", dims[0], dims[1], bounds[0], bounds[1], e);
    vp("normal", 0, 0, W, H);
    vp("x=1e9", 1000000000, 0, W, H);
    vp("x=-1e9", -1000000000, 0, W, H);
    vp("x=y=40000", 40000, 40000, W, H);
    vp("x=-40000,w=1e9", -40000, 0, 1000000000, H);
    vp("x=-20000,w=40000", -20000, 0, 40000, H);
    vp("x=-16384-32,w=16384+64", -16384 - 32, 0, 16384 + 64, H);
    vp("x=-32768-32,w=65536", -32768 - 32, 0, 65536, H);
    vp("x=-16400,w=16384", -16400, 0, 16384, H);
    vp("x=-32800,w=32832", -32800, 0, 32832, H);
    vp("y=-1e9,h=INT_MAX", 0, -1000000000, W, INT_MAX);
    vp("x=INT_MIN,w=INT_MAX", INT_MIN, INT_MIN, INT_MAX, INT_MAX);
    vp("w=-1", 0, 0, -1, H);
    vp("w=0", 0, 0, 0, 0);
    vp("x=16383,w=16384", 16383 - 40, 0, 16384, H);
    glViewport(0, 0, W, H);
    tri();
    glutSwapBuffers();
}
MAIN("a")
