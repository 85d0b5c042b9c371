/*
 * glu-trace: what libGLU's quadrics (and gluPickMatrix) send to GL, as glu_recorder.c prints
 * it, for every case of quadric_cases.h under every setting. It defines the
 * GL functions the quadrics call, so libGLU's calls bind to these; no GL
 * context is made. The same cases run in lightlab-glu-trace.
 */
#include <GL/glu.h>

#include "glu_recorder.h"
#include "quadric_cases.h"

void APIENTRY glBegin(GLenum mode) { grec_Begin(mode); }
void APIENTRY glEnd(void) { grec_End(); }
void APIENTRY glVertex2f(GLfloat x, GLfloat y) { grec_Vertex2f(x, y); }
void APIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) { grec_Vertex3f(x, y, z); }
void APIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) { grec_Normal3f(x, y, z); }
void APIENTRY glTexCoord2f(GLfloat s, GLfloat t) { grec_TexCoord2f(s, t); }
void APIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { grec_Translatef(x, y, z); }
void APIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { grec_Scalef(x, y, z); }

int main(void)
{
    LL_RUN_GLU_CASES();
    return 0;
}
