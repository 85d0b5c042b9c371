/*
 * The absurd-input programs' plumbing: a 64x64 window, and summary(), which
 * prints one line per case (lit pixels, their box, the centre pixel, a hash
 * of all pixels, glGetError) so that two backends compare case by case.
 */
#include <lightlab/glut.h>
#include <stdio.h>
#include <math.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#define W 64
#define H 64
static unsigned char px_[W * H * 4];
/* count pixels that differ from the clear colour (0,0,0,255 -> black) */
static void __attribute__((unused)) summary(const char *tag) {
    memset(px_, 0, sizeof px_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px_);
    int n = 0, x0 = W, y0 = H, x1 = -1, y1 = -1;
    unsigned long hash = 5381;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned char *p = px_ + 4 * (y * W + x);
            for (int k = 0; k < 4; k++) hash = hash * 33 + p[k];
            if (p[0] || p[1] || p[2]) {
                n++;
                if (x < x0) x0 = x;
                if (y < y0) y0 = y;
                if (x > x1) x1 = x;
                if (y > y1) y1 = y;
            }
        }
    unsigned char *c = px_ + 4 * ((H / 2) * W + W / 2);
    printf("%-34s lit=%4d bbox=[%d,%d..%d,%d] centre=(%d,%d,%d) hash=%08lx err=0x%04X\n", tag, n, x0, y0, x1, y1,
           c[0], c[1], c[2], hash & 0xffffffffUL, glGetError());
}
static void __attribute__((unused)) clear_all(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    while (glGetError() != GL_NO_ERROR) {}
}
static void __attribute__((unused)) tri(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.8f, -0.8f, 0);
    glColor3f(0, 1, 0); glVertex3f(0.8f, -0.8f, 0);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 0.8f, 0);
    glEnd();
}
#define MAIN(name) \
int main(int argc, char **argv) { \
    glutInit(&argc, argv); \
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE); \
    glutInitWindowSize(W, H); \
    glutCreateWindow(name); \
    glutDisplayFunc(display); \
    glutMainLoop(); \
    return 0; \
}
