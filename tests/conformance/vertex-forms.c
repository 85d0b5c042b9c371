/*
 * vertex-forms — conformance: the forms of glVertex, glNormal, glColor
 * (GL 2.1 §2.7) and glRect (§2.10) a course program calls. Prints the
 * current colour or normal after each colour and normal form, with the
 * extreme and middle values of each integer type (Table 2.9 maps them to
 * [0, 1] or [-1, 1]), and draws a grid of shapes, one vertex form each.
 * The texture coordinate forms too (kept and read back; nothing here
 * textures). The test compares the printed lines with Mesa's (every bit) and the
 * pixels, as for any conformance program.
 */
#include <lightlab/glut.h>
#include <limits.h>
#include <stdio.h>

static void show(const char *call, GLenum what)
{
    GLfloat v[4] = {-7, -7, -7, -7};
    glGetFloatv(what, v);
    printf("%-34s %.9g %.9g %.9g %.9g\n", call, v[0], v[1], v[2], what == GL_CURRENT_NORMAL ? 0.0 : v[3]);
}

static void colors(void)
{
    static const GLbyte b[4] = {-128, 0, 127, 63};
    static const GLubyte ub[4] = {0, 1, 128, 255};
    static const GLshort s[4] = {SHRT_MIN, -1, SHRT_MAX, 12345};
    static const GLushort us[4] = {0, 1, 32768, 65535};
    static const GLint i[4] = {INT_MIN, -1, INT_MAX, 123456789};
    static const GLuint ui[4] = {0, 1, 2147483648u, 4294967295u};
    static const GLdouble d[4] = {0.1, 0.2, 0.3, 0.4};
    glColor3b(-128, 0, 127);          show("glColor3b(-128, 0, 127)", GL_CURRENT_COLOR);
    glColor4bv(b);                    show("glColor4bv(-128, 0, 127, 63)", GL_CURRENT_COLOR);
    glColor3ub(0, 128, 255);          show("glColor3ub(0, 128, 255)", GL_CURRENT_COLOR);
    glColor4ubv(ub);                  show("glColor4ubv(0, 1, 128, 255)", GL_CURRENT_COLOR);
    glColor3s(SHRT_MIN, 0, SHRT_MAX); show("glColor3s(min, 0, max)", GL_CURRENT_COLOR);
    glColor4sv(s);                    show("glColor4sv(min, -1, max, 12345)", GL_CURRENT_COLOR);
    glColor3us(0, 32768, 65535);      show("glColor3us(0, 32768, 65535)", GL_CURRENT_COLOR);
    glColor4usv(us);                  show("glColor4usv(0, 1, 32768, 65535)", GL_CURRENT_COLOR);
    glColor3i(INT_MIN, 0, INT_MAX);   show("glColor3i(min, 0, max)", GL_CURRENT_COLOR);
    glColor4iv(i);                    show("glColor4iv(min, -1, max, 123456789)", GL_CURRENT_COLOR);
    glColor3ui(0, 2147483648u, 4294967295u); show("glColor3ui(0, 2^31, max)", GL_CURRENT_COLOR);
    glColor4uiv(ui);                  show("glColor4uiv(0, 1, 2^31, max)", GL_CURRENT_COLOR);
    glColor3d(0.1, 0.2, 0.3);         show("glColor3d(0.1, 0.2, 0.3)", GL_CURRENT_COLOR);
    glColor4dv(d);                    show("glColor4dv(0.1, 0.2, 0.3, 0.4)", GL_CURRENT_COLOR);
    glColor4d(2.0, -1.0, 0.5, 1.5);   show("glColor4d(2, -1, 0.5, 1.5) (unclamped)", GL_CURRENT_COLOR);
}

static void texcoords(void)
{
    static const GLshort s2[2] = {-3, 7};
    static const GLdouble d4[4] = {0.1, 0.2, 0.3, 0.4};
    glTexCoord1f(0.5f);               show("glTexCoord1f(0.5)", GL_CURRENT_TEXTURE_COORDS);
    glTexCoord2sv(s2);                show("glTexCoord2sv(-3, 7)", GL_CURRENT_TEXTURE_COORDS);
    glTexCoord3i(1, 2, 3);            show("glTexCoord3i(1, 2, 3)", GL_CURRENT_TEXTURE_COORDS);
    glTexCoord4dv(d4);                show("glTexCoord4dv(0.1, 0.2, 0.3, 0.4)", GL_CURRENT_TEXTURE_COORDS);
}

static void normals(void)
{
    static const GLbyte b[3] = {-128, 0, 127};
    static const GLshort s[3] = {SHRT_MIN, 100, SHRT_MAX};
    static const GLint i[3] = {INT_MIN, 1000, INT_MAX};
    static const GLdouble d[3] = {0.6, 0.0, 0.8};
    glNormal3b(-128, 1, 127);         show("glNormal3b(-128, 1, 127)", GL_CURRENT_NORMAL);
    glNormal3bv(b);                   show("glNormal3bv(-128, 0, 127)", GL_CURRENT_NORMAL);
    glNormal3s(SHRT_MIN, -1, SHRT_MAX); show("glNormal3s(min, -1, max)", GL_CURRENT_NORMAL);
    glNormal3sv(s);                   show("glNormal3sv(min, 100, max)", GL_CURRENT_NORMAL);
    glNormal3i(INT_MIN, 0, INT_MAX);  show("glNormal3i(min, 0, max)", GL_CURRENT_NORMAL);
    glNormal3iv(i);                   show("glNormal3iv(min, 1000, max)", GL_CURRENT_NORMAL);
    glNormal3d(0.0, 0.6, 0.8);        show("glNormal3d(0, 0.6, 0.8)", GL_CURRENT_NORMAL);
    glNormal3dv(d);                   show("glNormal3dv(0.6, 0, 0.8)", GL_CURRENT_NORMAL);
}

/* Cell k of a 4x4 grid over [-8, 8]^2 (units of the glOrtho below). */
static void cell(int k)
{
    glLoadIdentity();
    glTranslatef(-6.0f + 4.0f * (k % 4), 6.0f - 4.0f * (k / 4), 0.0f);
}

static void shapes(void)
{
    static const GLshort s2[2] = {1, -1};
    static const GLint i3[3] = {-1, 1, 0};
    static const GLfloat f4[4] = {0.5f, 0.5f, 0.0f, 0.5f};  /* w = 0.5: (1, 1) */
    static const GLfloat f2[2] = {1.0f, -1.0f};
    static const GLshort s4[4] = {-1, 0, 0, 1};
    static const GLint i4[4] = {0, -1, 0, 1};
    static const GLdouble d4[4] = {2, 0, 0, 2};
    static const GLint ri1[2] = {-1, 0}, ri2[2] = {1, 1};
    static const GLfloat rf1[2] = {-1, -1}, rf2[2] = {0, 0};
    static const GLdouble d2[2] = {-1.5, 1.0};
    static const GLshort r1[2] = {-1, -1}, r2[2] = {1, 1};
    static const GLdouble rd1[2] = {-1.5, -0.5}, rd2[2] = {1.5, 0.5};
    cell(0); glColor3ub(255, 0, 0);
    glBegin(GL_TRIANGLES); glVertex2s(-1, -1); glVertex2sv(s2); glVertex2s(0, 1); glEnd();
    cell(1); glColor3ub(0, 255, 0);
    glBegin(GL_TRIANGLES); glVertex2i(-1, -1); glVertex3iv(i3 + 0); glVertex3i(1, -1, 0); glEnd();
    cell(2); glColor3ub(0, 0, 255);
    glBegin(GL_TRIANGLES); glVertex4f(-1, -1, 0, 1); glVertex4fv(f4); glVertex2fv(f2); glEnd();
    cell(3); glColor3us(65535, 65535, 0);
    /* a texture coordinate new to the vertex format in the middle (Mesa splits its draw there) */
    glBegin(GL_QUADS); glVertex2d(-1.5, -1.0); glVertex2d(1.5, -1.0); glTexCoord2f(0.5f, 0.5f);
    glVertex3d(1.5, 1.0, 0.0); glVertex2dv(d2); glEnd();
    cell(4); glColor3b(127, 0, 127);
    glBegin(GL_TRIANGLE_FAN); glVertex4d(0, 0, 0, 1); glVertex4s(2, 0, 0, 2); glVertex4i(0, 1, 0, 1);
    glVertex4sv(s4); glVertex4iv(i4); glVertex4dv(d4); glEnd();
    cell(5); glColor3f(1, 0.5f, 0); glRects(-1, -1, 1, 1);
    cell(6); glColor3f(0, 0.5f, 1); glRecti(1, 1, -1, -1);  /* the other winding */
    cell(7); glColor3f(0.5f, 1, 0.5f); glRectf(-1.5f, -0.25f, 1.5f, 0.25f);
    cell(8); glColor3f(1, 1, 1); glRectd(-0.25, -1.5, 0.25, 1.5);
    cell(9); glColor3f(1, 0, 1); glRectsv(r1, r2);
    cell(10); glColor3f(0, 1, 1); glRectdv(rd1, rd2);
    cell(11); glColor3f(1, 1, 0); glRectiv(ri1, ri2);
    cell(12); glColor3f(0.5f, 0.5f, 0.5f); glRectfv(rf1, rf2);
    /* Lit: the normal forms reach the lighting. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    cell(13); glNormal3b(0, 0, 127); glRectf(-1, -1, 1, 1);
    cell(14); glNormal3s(0, 23170, 23170); glRectf(-1, -1, 1, 1);
    cell(15); glNormal3i(INT_MAX / 2, 0, INT_MAX / 2); glRectf(-1, -1, 1, 1);
    glDisable(GL_LIGHTING);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-8, 8, -8, 8, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    colors();
    normals();
    texcoords();
    shapes();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("vertex forms");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
