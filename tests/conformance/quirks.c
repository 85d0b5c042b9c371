/*
 * quirks — conformance: where Mesa departs from GL 2.1, one panel each
 * (left to right, top to bottom, in a 4x3 grid). The reference copies each departure as
 * a named quirk (reference/quirks.cpp) so that it stays bit-identical with
 * Mesa; with --reference spec it follows the specification instead, and
 * differs from Mesa in these panels only.
 *   1 material-at-next-draw: glColor, a glMaterial outside glBegin/glEnd,
 *     then glColorMaterial and glEnable(GL_COLOR_MATERIAL): GL 2.1 §2.14.3
 *     makes the diffuse the current colour (orange); Mesa applies the
 *     glMaterial again at the draw (blue).
 *   2 light-scalar-vector-pname: glLightf(GL_LIGHT0, GL_POSITION, 1):
 *     §2.14.1 (Table 2.10: glLightf takes a scalar pname) makes it
 *     GL_INVALID_ENUM, the light stays at (0, 0, 1, 0); Mesa takes it as
 *     (1, 0, 0, 0): a grey sphere lit from the right.
 *   3 line-loop-loses-vertex: a square GL_LINE_LOOP with a glNormal and a
 *     glColor, both new to the vertex format, before its last vertex:
 *     §2.6.1 draws the four sides; Mesa loses the third vertex, so the
 *     top side is missing (the segment to the last vertex starts at the
 *     first one, along the left side).
 *   4 rect-as-quads: a lit glRectf under GL_FLAT: §2.10 makes it a
 *     GL_POLYGON, coloured by its first corner's lighting (bottom left); Mesa
 *     draws GL_QUADS, coloured by the last corner's (top left).
 *   5 signed-array-normalization: four bands coloured by a GL_BYTE colour
 *     array: Table 2.9 maps 33 to 67/255; Mesa's arrays map it to 66/255
 *     (GL 4.2's rule), one step darker in every channel but a few.
 *   6 bitmap-cache: text drawn with half alpha and blending on, then
 *     blending turned off and text of another colour drawn: §3.7 blends
 *     the first text; Mesa keeps its bitmaps back and draws them when the
 *     second text comes, with the state validated for it: no blending
 *     (opaque yellow).
 *   7 bitmap-fog-at-eye: text at eye distance 1.5 under linear fog from 0
 *     to 4: §3.10 fogs it by f = 0.625 (a greyed red); Mesa fogs it as if
 *     at the eye, f = 1 (pure red).
 *   8 polygon-offset-any-enable: a green square in the plane of a grey
 *     one drawn before it, with glPolygonOffset(0, -40) and only
 *     GL_POLYGON_OFFSET_LINE on: §3.5.5 does not offset a filled polygon
 *     then, so it loses the depth test (grey); Mesa pulls it forward (green).
 *   9 polygon-offset-first-triangle: one draw, front faces filled and back
 *     faces as lines, GL_POLYGON_OFFSET_FILL on and GL_POLYGON_OFFSET_LINE
 *     off: a back face first, then a front face in the grey square's plane:
 *     §3.5.5 offsets the front face (yellow); Mesa does as the first
 *     triangle says and does not (grey).
 * Panels 10 to 12 are where Mesa was said to depart and Mesa 22.3 does not
 * (measured: all four modes agree there):
 *  10 a glColor3f after a glColor4f with alpha 0.25 between glBegin and
 *     glEnd, blended: §2.7 sets alpha to 1, and Mesa does;
 *  11 a glColor and a glMaterial new to the vertex format in the middle of
 *     a GL_LINE_LOOP (each splits Mesa's draw there): §2.6.1 still closes
 *     the loop, and Mesa does;
 *  12 a glNormal and a glColor new to the vertex format after the second
 *     vertex of a GL_LINE_LOOP: Mesa keeps every side.
 */
#include <lightlab/glut.h>

static const GLfloat blue[] = {0.1, 0.2, 1.0, 1.0}, grey[] = {0.6, 0.6, 0.6, 1.0}, front[] = {0.0, 0.0, 1.0, 0.0};

static void panel(int i)
{
    glViewport((i % 4) * 200, (2 - i / 4) * 200, 200, 200);
}

/* 1 material-at-next-draw: glMaterial outside glBegin/glEnd, then colour material on. */
static void material_at_next_draw(void)
{
    panel(0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColor3f(1.0, 0.5, 0.0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glutSolidSphere(1.0, 32, 32);
    glDisable(GL_COLOR_MATERIAL);
}

/* 2 light-scalar-vector-pname: glLightf(GL_LIGHT0, GL_POSITION, 1). */
static void light_scalar_vector_pname(void)
{
    panel(1);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);  /* the same material on every mode, whatever panel 1 left */
    glLightf(GL_LIGHT0, GL_POSITION, 1.0);
    glutSolidSphere(1.0, 32, 32);
    glDisable(GL_LIGHTING);
}

/* 3 line-loop-loses-vertex: a glNormal and a glColor new to the vertex format before the last vertex. */
static void line_loop_loses_vertex(void)
{
    panel(2);
    glColor3f(1.0, 1.0, 0.0);
    glTranslatef(0.0, 0.0, 0.0);  /* a flush: the glNormal and glColor below are new to the vertex format */
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.8, -0.8);
    glVertex2f(0.8, -0.8);
    glVertex2f(0.8, 0.8);
    glNormal3f(0.0, 0.0, 1.0);
    glColor3f(0.0, 1.0, 1.0);
    glVertex2f(-0.8, 0.8);
    glEnd();
}

/* 4 rect-as-quads: a lit glRectf under GL_FLAT. */
static void rect_as_quads(void)
{
    panel(3);
    {
        /* A light at the bottom left corner's side: the corners' lighting differs. */
        GLfloat near_corner[] = {-1.0, -1.0, 0.5, 1.0}, white[] = {1.0, 1.0, 1.0, 1.0};
        glPushMatrix();
        glLoadIdentity();
        glLightfv(GL_LIGHT1, GL_POSITION, near_corner);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
        glPopMatrix();
        glDisable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        glEnable(GL_LIGHTING);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
        glNormal3f(0.0, 0.0, 1.0);
        glShadeModel(GL_FLAT);
        glRectf(-0.9, -0.9, 0.9, 0.9);
        glShadeModel(GL_SMOOTH);
        glDisable(GL_LIGHT1);
        glEnable(GL_LIGHT0);
        glDisable(GL_LIGHTING);
    }
}

/* 5 signed-array-normalization: four bands coloured by a GL_BYTE colour array. */
static void signed_array_normalization(void)
{
    panel(4);
    {
        /* Colours from a GL_BYTE array: four bands, a triangle pair each. */
        static const GLfloat corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
        static GLfloat quad[6 * 4 * 2];
        static GLbyte colors[6 * 4 * 3];
        int band, v;
        for (band = 0; band < 4; band++)
            for (v = 0; v < 6; v++) {
                quad[(band * 6 + v) * 2] = corners[v * 2];
                quad[(band * 6 + v) * 2 + 1] = -1.0f + (band + (corners[v * 2 + 1] + 1.0f) / 2.0f) * 0.5f;
                colors[(band * 6 + v) * 3] = (GLbyte)(33 + 30 * band);
                colors[(band * 6 + v) * 3 + 1] = (GLbyte)(100 - 20 * band);
                colors[(band * 6 + v) * 3 + 2] = (GLbyte)(17 * band + 5);
            }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, quad);
        glColorPointer(3, GL_BYTE, 0, colors);
        glDrawArrays(GL_TRIANGLES, 0, 24);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
}

/* 6 bitmap-cache: blended text, then blending off and text of another colour. */
static void bitmap_cache(void)
{
    panel(5);
    /* Text blended, then blending off and text of another colour: Mesa
     * draws the first text when the second comes, without blending. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0, 0.8, 0.2, 0.5);
    glRasterPos2f(-1.0, 0.1);
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)"blended");
    glDisable(GL_BLEND);
    glColor3f(0.3, 0.3, 0.9);
    glRasterPos2f(-1.0, -0.5);
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)"opaque");
}

/* 7 bitmap-fog-at-eye: text at eye distance 1.5 under linear fog from 0 to 4. */
static void bitmap_fog_at_eye(void)
{
    panel(6);
    {
        GLfloat mist[] = {0.6, 0.6, 0.6, 1.0};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0);
        glFogf(GL_FOG_END, 4.0);
        glFogfv(GL_FOG_COLOR, mist);
        glColor3f(1.0, 0.0, 0.0);
        glRasterPos3f(-1.0, -0.2, -1.5);
        glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)"fog");
        glFlush(); /* Mesa draws its bitmaps now, with this fog */
        glDisable(GL_FOG);
    }
}

/* 8 polygon-offset-any-enable: a filled square offset with only GL_POLYGON_OFFSET_LINE on. */
static void polygon_offset_any_enable(void)
{
    panel(7);
    glColor3f(0.5, 0.5, 0.5);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(0.0, -40.0);
    glColor3f(0.2, 0.8, 0.3);
    glRectf(-0.6, -0.6, 0.6, 0.6);
    glDisable(GL_POLYGON_OFFSET_LINE);
}

/* 9 polygon-offset-first-triangle: a back face as lines, then a front face filled, in one draw. */
static void polygon_offset_first_triangle(void)
{
    panel(8);
    glColor3f(0.5, 0.5, 0.5);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0, -40.0);
    glColor3f(0.9, 0.8, 0.1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9, 0.9); /* clockwise: a back face, drawn as lines */
    glVertex2f(-0.5, 0.9);
    glVertex2f(-0.7, 0.5);
    glVertex2f(-0.6, -0.6); /* counter-clockwise: a front face, filled */
    glVertex2f(0.6, -0.6);
    glVertex2f(0.0, 0.6);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* 10 a glColor3f after a glColor4f with alpha 0.25 inside glBegin/glEnd, blended: alpha is 1. */
static void color3_after_color4(void)
{
    panel(9);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -0.2);
    glVertex2f(1.0, -0.2);
    glVertex2f(1.0, 0.2);
    glVertex2f(-1.0, 0.2);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor4f(1.0, 0.0, 0.0, 0.25);
    glVertex2f(-1.0, -1.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(1.0, -1.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    glDisable(GL_BLEND);
}

/* 11 a glColor and a glMaterial new to the vertex format in the middle of a GL_LINE_LOOP: still closed. */
static void line_loop_split_mid(void)
{
    panel(10);
    glColor3f(1.0, 1.0, 0.0);
    glTranslatef(0.0, 0.0, 0.0);  /* a flush: the next glColor is new to the vertex format */
    glBegin(GL_LINE_LOOP);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glColor3f(0.0, 1.0, 1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
    /* The same lighting on every mode, whatever panels 1 and 2 left. */
    glLightfv(GL_LIGHT0, GL_POSITION, front);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glEnable(GL_LIGHTING);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.6, -0.6);
    glVertex2f(0.6, -0.6);
    glMaterialfv(GL_FRONT, GL_EMISSION, blue);
    glVertex2f(0.6, 0.6);
    glVertex2f(-0.6, 0.6);
    glEnd();
    glDisable(GL_LIGHTING);
}

/* 12 a glNormal and a glColor new to the vertex format after a GL_LINE_LOOP's second vertex. */
static void line_loop_split_after_second(void)
{
    panel(11);
    glColor3f(1.0, 1.0, 0.0);
    glTranslatef(0.0, 0.0, 0.0);  /* a flush, as in panel 11 */
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.8, -0.8);
    glVertex2f(0.8, -0.8);
    glNormal3f(0.0, 0.0, 1.0);
    glColor3f(0.0, 1.0, 1.0);
    glVertex2f(0.8, 0.8);
    glVertex2f(-0.8, 0.8);
    glEnd();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    material_at_next_draw();
    light_scalar_vector_pname();
    line_loop_loses_vertex();
    rect_as_quads();
    signed_array_normalization();
    bitmap_cache();
    bitmap_fog_at_eye();
    polygon_offset_any_enable();
    polygon_offset_first_triangle();
    color3_after_color4();
    line_loop_split_mid();
    line_loop_split_after_second();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(800, 600);
    glutCreateWindow("quirks");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
