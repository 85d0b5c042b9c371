/*
 * integer-arrays — conformance: colour and normal arrays of every integer
 * type (and double), one cell each, unlit colours then lit normals. Signed
 * types are normalised as Mesa does (quirk signed-array-normalization, GL
 * 4.2's rule), unsigned ones as GL 2.1 says; the reference took signed ones
 * unnormalised before (a colour of 33 was white).
 */
#include <lightlab/glut.h>
#include <limits.h>
static GLfloat pos[12] = {-1,-1, 1,-1, 1,1, -1,-1, 1,1, -1,1};
static void cell(int k) { glViewport((k % 8) * 32, (k / 8) * 32, 32, 32); }
#define COLORS(T, GLT, a, b, c) { T v[18]; int i; for (i = 0; i < 6; i++) { v[i*3] = a; v[i*3+1] = b; v[i*3+2] = c; } \
    glColorPointer(3, GLT, 0, v); glDrawArrays(GL_TRIANGLES, 0, 6); }
#define NORMALS(T, GLT, a, b, c) { T v[18]; int i; for (i = 0; i < 6; i++) { v[i*3] = a; v[i*3+1] = b; v[i*3+2] = c; } \
    glNormalPointer(GLT, 0, v); glDrawArrays(GL_TRIANGLES, 0, 6); }
void display(void)
{
    int k = 0;
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glEnableClientState(GL_COLOR_ARRAY);
    cell(k++); COLORS(GLbyte, GL_BYTE, 127, 0, 64)
    cell(k++); COLORS(GLbyte, GL_BYTE, -1, 33, 100)
    cell(k++); COLORS(GLubyte, GL_UNSIGNED_BYTE, 255, 1, 128)
    cell(k++); COLORS(GLshort, GL_SHORT, SHRT_MAX, 0, 16384)
    cell(k++); COLORS(GLshort, GL_SHORT, 100, 12345, 20000)
    cell(k++); COLORS(GLushort, GL_UNSIGNED_SHORT, 65535, 257, 32768)
    cell(k++); COLORS(GLint, GL_INT, INT_MAX, 0, 1 << 30)
    cell(k++); COLORS(GLint, GL_INT, 123456789, 987654321, 1500000000)
    cell(k++); COLORS(GLuint, GL_UNSIGNED_INT, 4294967295u, 16843009u, 2147483648u)
    cell(k++); COLORS(GLdouble, GL_DOUBLE, 0.3, 0.6, 0.9)
    glDisableClientState(GL_COLOR_ARRAY);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glEnableClientState(GL_NORMAL_ARRAY);
    cell(k++); NORMALS(GLbyte, GL_BYTE, 40, 30, 100)
    cell(k++); NORMALS(GLshort, GL_SHORT, 4000, 12000, 20000)
    cell(k++); NORMALS(GLint, GL_INT, 400000000, 300000000, 1000000000)
    cell(k++); NORMALS(GLdouble, GL_DOUBLE, 0.3, 0.2, 0.9)
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);
    glutSwapBuffers();
}
int main(int argc, char **argv){ glutInit(&argc, argv); glutInitWindowSize(256, 64); glutCreateWindow("integer arrays"); glutDisplayFunc(display); glutMainLoop(); return 0; }
