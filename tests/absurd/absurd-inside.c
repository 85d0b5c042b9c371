/*
 * Commands inside glBegin/glEnd that are errors there, and the primitive
 * that is still drawn around them.
 */
#include "probe.h"
static float f[16];
#define T(name, call) do { while (glGetError()) {} glBegin(GL_TRIANGLES); call; glEnd(); GLenum e_ = glGetError(); printf("%-28s inside Begin/End -> 0x%04X\n", name, e_); } while (0)
void display(void) {
    clear_all();
    T("glVertexPointer", glVertexPointer(3, GL_FLOAT, 0, f));
    T("glNormalPointer", glNormalPointer(GL_FLOAT, 0, f));
    T("glColorPointer", glColorPointer(3, GL_FLOAT, 0, f));
    T("glEnableClientState", glEnableClientState(GL_VERTEX_ARRAY));
    T("glDisableClientState", glDisableClientState(GL_VERTEX_ARRAY));
    T("glFlush", glFlush());
    T("glFinish", glFinish());
    const GLubyte *s = NULL;
    T("glGetString", s = glGetString(GL_VENDOR));
    printf("   glGetString returned %s\n", s ? "non-NULL" : "NULL");
    T("glMaterialfv (allowed)", glMaterialfv(GL_FRONT, GL_DIFFUSE, f));
    T("glMaterialf SHININESS 200", glMaterialf(GL_FRONT, GL_SHININESS, 200));
    T("glNormal3f (allowed)", glNormal3f(0, 0, 1));
    T("glColor3f (allowed)", glColor3f(1, 1, 1));
    T("glGetLightfv", glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f));
    T("glPixelStorei", glPixelStorei(GL_PACK_ALIGNMENT, 4));
    T("glReadPixels", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, f));
    T("glHint", glHint(GL_FOG_HINT, GL_NICEST));
    T("glLineWidth", glLineWidth(1));
    glutSwapBuffers();
}
MAIN("e2")
