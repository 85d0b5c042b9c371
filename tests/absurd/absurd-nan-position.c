/*
 * A NaN in the modelview translation under lighting: nothing drawn.
 */
#include <lightlab/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
static int W = 64, H = 64;
static unsigned char *px;
static int count(void) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int n = 0;
    for (int i = 0; i < W * H; i++) n += px[4 * i] != 0;
    return n;
}
static unsigned rs = 12345;
static float rnd(void) { rs = rs * 1103515245u + 12345u; return ((rs >> 8) & 0xffff) / 32768.0f - 1.0f; }
void display(void) {
    px = malloc((size_t)W * H * 4);
    int total = 0, nonzero = 0;
    const char *modes = getenv("MODE") ? getenv("MODE") : "nan";
    for (int t = 0; t < 600; t++) {
        glClearColor(0, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT);
        float v[3][3];
        for (int i = 0; i < 3; i++) for (int k = 0; k < 2; k++) v[i][k] = rnd() * (t % 3 == 0 ? 3.0f : 1.0f);
        for (int i = 0; i < 3; i++) v[i][2] = 0;
        int bad = t % 3;
        float val = !strcmp(modes, "nan") ? NAN : !strcmp(modes, "inf") ? INFINITY : -INFINITY;
        v[bad][(t / 3) % 3] = val;
        glColor3f(1, 1, 1);
        if (t % 2) {
            glBegin(GL_TRIANGLES);
            for (int i = 0; i < 3; i++) glVertex3f(v[i][0], v[i][1], v[i][2]);
            glEnd();
        } else {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(3, GL_FLOAT, 0, v);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glDisableClientState(GL_VERTEX_ARRAY);
        }
        int n = count();
        total += n; nonzero += n > 0;
        if (n) printf("t=%d bad=%d comp=%d lit=%d\n", t, bad, (t / 3) % 3, n);
    }
    printf("SUMMARY %s %dx%d: triangles with pixels=%d total px=%d\n", modes, W, H, nonzero, total);
    glutSwapBuffers();
}
int main(int argc, char **argv) {
    if (getenv("SIZE")) W = H = atoi(getenv("SIZE"));
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(W, H);
    glutCreateWindow("b2");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
