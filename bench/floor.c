/*
 * bench-floor OUT.png: the floor of ci/bench. What `spotlight --backend
 * osmesa --output OUT.png` does, as a bare C program would do it with no
 * lightlab at all: link libOSMesa, make a 900x900 context, draw the slide's
 * spotlight scene (the same lights and a 40x40 sphere built as freeglut
 * builds it), glReadPixels, and write the PNG with libpng's defaults.
 * lightlab's whole-run times are reported as ratios to this one.
 *
 * bench-floor OUT.png LEVEL FILTER: the same with the zlib level and the PNG
 * row filter (none, sub, up, avg, paeth) given, so that ci/bench can also
 * show the floor with lightlab's own PNG settings: the same work, exactly.
 */
#include <GL/osmesa.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 900, H = 900, SLICES = 40, STACKS = 40 };

/* gluLookAt(0,1,1, 0,0,0, 0,1,0), in float as libGLU computes it. */
static void look_at(void)
{
    float f[3] = {0.0f, -1.0f, -1.0f}, up[3] = {0.0f, 1.0f, 0.0f}, s[3], u[3], r;
    r = sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    f[0] /= r, f[1] /= r, f[2] /= r;
    s[0] = f[1] * up[2] - f[2] * up[1], s[1] = f[2] * up[0] - f[0] * up[2], s[2] = f[0] * up[1] - f[1] * up[0];
    r = sqrtf(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    s[0] /= r, s[1] /= r, s[2] /= r;
    u[0] = s[1] * f[2] - s[2] * f[1], u[1] = s[2] * f[0] - s[0] * f[2], u[2] = s[0] * f[1] - s[1] * f[0];
    {
        GLfloat m[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1};
        glMultMatrixf(m);
    }
    glTranslated(0.0, -1.0, -1.0);
}

/* A unit sphere as freeglut 3 builds it: one triangle strip per stack. */
static void sphere(void)
{
    static GLfloat v[(SLICES * (STACKS - 1) + 2) * 3];
    static GLushort strip[2 * (SLICES + 1)];
    float sin1[SLICES], cos1[SLICES], sin2[STACKS + 1], cos2[STACKS + 1];
    const float a1 = 2 * (GLfloat)M_PI / (GLfloat)-SLICES, a2 = (GLfloat)M_PI / (GLfloat)STACKS;
    const int n = SLICES * (STACKS - 1) + 2;
    int i, j, k = 3;
    for (i = 0; i < SLICES; i++) sin1[i] = (float)sin((double)(a1 * i)), cos1[i] = (float)cos((double)(a1 * i));
    for (i = 0; i <= STACKS; i++) sin2[i] = (float)sin((double)(a2 * i)), cos2[i] = (float)cos((double)(a2 * i));
    sin1[0] = 0, cos1[0] = 1, sin2[0] = 0, cos2[0] = 1, sin2[STACKS] = 0, cos2[STACKS] = -1;
    v[0] = 0, v[1] = 0, v[2] = 1;
    for (i = 1; i < STACKS; i++)
        for (j = 0; j < SLICES; j++, k += 3)
            v[k] = cos1[j] * sin2[i], v[k + 1] = sin1[j] * sin2[i], v[k + 2] = cos2[i];
    v[k] = 0, v[k + 1] = 0, v[k + 2] = -1;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, v);
    for (i = 0; i < STACKS; i++) {
        const int offset = i == 0 ? 0 : 1 + (i - 1) * SLICES;
        for (j = 0; j < SLICES; j++) {
            if (i == 0) strip[2 * j] = (GLushort)(j + 1), strip[2 * j + 1] = 0;
            else if (i == STACKS - 1) strip[2 * j] = (GLushort)(n - 1), strip[2 * j + 1] = (GLushort)(offset + j);
            else strip[2 * j] = (GLushort)(offset + j + SLICES), strip[2 * j + 1] = (GLushort)(offset + j);
        }
        strip[2 * SLICES] = strip[0], strip[2 * SLICES + 1] = strip[1];
        glDrawElements(GL_TRIANGLE_STRIP, 2 * (SLICES + 1), GL_UNSIGNED_SHORT, strip);
    }
}

/* The slide's spotlight scene: the camera, the projection, a white light and a spotlight, the sphere. */
static void spotlight_scene(void)
{
    GLfloat position0[] = {2, 2, 2, 1}, position1[] = {-2, 0, 0, 1}, direction[] = {1, 0, 0, 0};
    GLfloat white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
    glViewport(0, 0, W, H);
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    look_at();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -2, 2);
    glLightfv(GL_LIGHT0, GL_POSITION, position0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, position1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2.5f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    sphere();
    glFinish();
}

/* The pixels, top row first, RGB, through libpng: its defaults, or LEVEL and FILTER; 1 where it cannot write. */
static int write_png(const char *path, int level, int filter)
{
    static unsigned char rgb[W * H * 3];
    png_structp png;
    png_infop info;
    FILE *f;
    int y;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    f = fopen(path, "wb");
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png_create_info_struct(png);
    if (!f || !png || !info || setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "bench-floor: cannot write %s\n", path);
        return 1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (level >= 0) {
        png_set_compression_level(png, level);
        png_set_filter(png, PNG_FILTER_TYPE_BASE, filter);
    }
    png_write_info(png, info);
    for (y = H - 1; y >= 0; y--) png_write_row(png, rgb + (size_t)y * W * 3);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    if (fclose(f) != 0) return 1;
    return 0;
}

int main(int argc, char **argv)
{
    static unsigned char pixels[W * H * 4];
    OSMesaContext ctx;
    int i, level = -1, filter = -1;
    if (argc == 4) {
        const char *names[] = {"none", "sub", "up", "avg", "paeth"};
        const int masks[] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG, PNG_FILTER_PAETH};
        level = atoi(argv[2]);
        for (i = 0; i < 5; i++)
            if (strcmp(argv[3], names[i]) == 0) filter = masks[i];
    }
    if ((argc != 2 && argc != 4) || (argc == 4 && (filter < 0 || level < 0 || level > 9))) {
        fprintf(stderr, "usage: bench-floor OUT.png [LEVEL none|sub|up|avg|paeth]\n");
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bench-floor: no OSMesa context\n");
        return 1;
    }
    spotlight_scene();
    if (write_png(argv[1], level, filter) != 0) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
