/*
 * bitmap-text — conformance: the current raster position (GL 2.1 §2.13,
 * GL 1.4's glWindowPos) and glBitmap (§3.7), as text in course programs
 * uses them: GLUT's fonts at glRasterPos under a perspective with the depth
 * test on (text behind a sphere is hidden), a raster colour lit by the
 * lighting equation, a raster position outside the view volume (nothing
 * drawn, and glBitmap does not move it), fractional positions and origins,
 * the unpack state (LSB first, row length, skipped rows and pixels, the
 * alignment), a font compiled into display lists one list a character (the
 * bits unpacked at compile time), blending, and glBitmap(NULL) to move.
 */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (GL 1.4) */
#include <lightlab/glut.h>

static const GLubyte arrow[] = {0x18, 0x00, 0x3C, 0x00, 0x7E, 0x00, 0xFF, 0x00,
                                0x18, 0x00, 0x18, 0x00, 0x18, 0x00, 0x18, 0x00};  /* 8x8, rows of 2 bytes */
static const GLubyte wide[] = {0xF0, 0x0F, 0xAA, 0x55, 0x33, 0xCC, 0x81, 0x7E};     /* 16x4, LSB tests */

static void text(const char *s) { glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)s); }

/* A sphere, then text in front of it, beside it and behind it. */
static void text_and_depth(void)
{
    GLfloat position[] = {0.0f, 0.0f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glutSolidSphere(0.6, 24, 24);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos3f(-0.9f, 0.1f, 0.8f);
    text("in front");
    glRasterPos3f(-0.9f, -0.2f, -1.0f);
    text("behind the sphere");
    glColor3f(0.5f, 1.0f, 0.5f);
    glRasterPos3f(-1.4f, 1.3f, 0.0f);
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)"Lit & unlit");
}

/* The raster colour lit: a gold material under GL_LIGHT0. */
static void lit_raster_colour(void)
{
    GLfloat gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos2f(-1.5f, 0.9f);
    glDisable(GL_LIGHTING);
    text("lit raster colour");
}

/* Outside the view volume: invalid, nothing drawn, and it stays so until the next glRasterPos. */
static void invalid_raster_position(void)
{
    glRasterPos3f(0.0f, 0.0f, 6.0f);
    text("never drawn");
    glBitmap(0, 0, 0.0f, 0.0f, -100.0f, -100.0f, NULL);
    text("still not");
}

/* Window coordinates, fractional positions and origins, glBitmap(NULL). */
static void window_positions(void)
{
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.5f, 0.9f);
    glWindowPos2f(10.6f, 20.4f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glBitmap(8, 8, 0.5f, 0.25f, 9.75f, 0.0f, arrow);
    glBitmap(8, 8, 0.0f, 0.0f, 9.75f, 0.5f, arrow);
    glBitmap(0, 0, 0.0f, 0.0f, 5.5f, 3.25f, NULL);
    glBitmap(8, 8, -1.5f, 2.0f, 10.0f, 0.0f, arrow);
}

/* The unpack state: LSB first, a row length, skipped rows and pixels. */
static void unpack_state(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(10, 40);
    glBitmap(16, 4, 0.0f, 0.0f, 20.0f, 0.0f, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glBitmap(16, 4, 0.0f, 0.0f, 20.0f, 0.0f, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glBitmap(9, 3, 0.0f, 0.0f, 20.0f, 0.0f, wide);
}

/* A font in display lists, one list a character, compiled with the unpack state above, drawn after it is reset. */
static void display_list_font(void)
{
    GLuint base = glGenLists(2);
    glNewList(base, GL_COMPILE);
    glBitmap(9, 3, 0.0f, 0.0f, 11.0f, 0.0f, wide);
    glEndList();
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE);
    glWindowPos2i(100, 40);
    glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, arrow);
    glEndList();
    glCallList(base);
    glCallList(base);
    glCallList(base + 1);
}

/* Blended text, and text in every font. */
static void blended_and_fonts(void)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.8f, 0.2f, 0.5f);
    glWindowPos2i(10, 60);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"half alpha 9x15");
    glDisable(GL_BLEND);
    glColor3f(0.8f, 0.9f, 1.0f);
    glWindowPos2i(10, 80);
    glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char *)"8x13 ");
    glutBitmapString(GLUT_BITMAP_HELVETICA_10, (const unsigned char *)"Helvetica 10 ");
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"18 ");
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_10, (const unsigned char *)"Times 10");
}

void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    text_and_depth();
    lit_raster_colour();
    invalid_raster_position();
    window_positions();
    unpack_state();
    display_list_font();
    blended_and_fonts();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("bitmap-text");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
