/*
 * glu-math: gluProject, gluUnProject and gluGetString(GLU_VERSION) on a set
 * of matrices and points, results as exact hex. Built twice, with libGLU
 * (glu-math-libglu) and with lightlab (glu-math); tests/test_geometry.cpp
 * compares the two outputs, line for line. The matrices are a perspective
 * and a rotated, translated, scaled modelview with awkward values, and a
 * singular modelview (whose product with the projection is not quite
 * singular, in libGLU as here); no GL context is needed.
 */
#ifdef LIGHTLAB
#include <lightlab/glut.h>
#else
#include <GL/glu.h>
#endif
#include <math.h>
#include <stdio.h>

static void perspective(double fovy, double aspect, double n, double f, double m[16])
{
    double t = 1.0 / tan(fovy * 3.14159265358979323846 / 360.0);
    int i;
    for (i = 0; i < 16; i++) m[i] = 0;
    m[0] = t / aspect;
    m[5] = t;
    m[10] = (f + n) / (n - f);
    m[11] = -1;
    m[14] = 2 * f * n / (n - f);
}

static void modelview(double a, double s, double tx, double ty, double tz, double m[16])
{
    double c = cos(a), n = sin(a);
    int i;
    for (i = 0; i < 16; i++) m[i] = 0;
    m[0] = c * s; m[1] = n * s * 0.3; m[2] = -n * s;
    m[4] = 0.1 * s; m[5] = s; m[6] = 0.7 * s;
    m[8] = n * s; m[9] = -0.2 * s; m[10] = c * s;
    m[12] = tx; m[13] = ty; m[14] = tz; m[15] = 1;
}

int main(void)
{
    static const GLint view[4] = {10, 20, 640, 480};
    double proj[16], model[16], singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 1, 3, 1, 4, 1};
    int k, p;
    printf("GLU_VERSION %s\n", (const char *)gluGetString(GLU_VERSION));
    for (k = 0; k < 6; k++) {
        perspective(30.0 + 13.7 * k, 1.3333333333 + 0.1 * k, 0.5 + 0.25 * k, 20.0 + 7 * k, proj);
        modelview(0.3 + 0.71 * k, 0.5 + 0.37 * k, 0.1 * k - 0.3, 0.25 - 0.05 * k, -5.0 - k, model);
        for (p = 0; p < 5; p++) {
            double x = 0.3 * p - 0.6, y = 0.7 - 0.21 * p, z = 0.11 * p * k - 0.4, wx, wy, wz, ox, oy, oz;
            GLint a = gluProject(x, y, z, model, proj, view, &wx, &wy, &wz);
            GLint b = gluUnProject(wx, wy, wz, model, proj, view, &ox, &oy, &oz);
            printf("%d %d: project %d %a %a %a unproject %d %a %a %a\n", k, p, a, wx, wy, wz, b, ox, oy, oz);
        }
    }
    {
        double ox = -7, oy = -7, oz = -7;
        GLint b = gluUnProject(100, 100, 0.5, singular, proj, view, &ox, &oy, &oz);
        printf("singular: unproject %d %a %a %a\n", b, ox, oy, oz);
    }
    return 0;
}
