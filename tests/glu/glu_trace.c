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
    GLUquadric *q = gluNewQuadric();
#define SHAPE(name, call) grec_case(name, style, normals, orientation, texture); call; grec_end();
#define SETTING(s, n, o, t)                                                      \
    {                                                                            \
        const GLenum style = s, normals = n, orientation = o;                    \
        const GLboolean texture = t;                                             \
        gluQuadricDrawStyle(q, style);                                           \
        gluQuadricNormals(q, normals);                                           \
        gluQuadricOrientation(q, orientation);                                   \
        gluQuadricTexture(q, texture);                                           \
        LL_QUADRIC_SHAPES(SHAPE)                                                 \
    }
    LL_QUADRIC_SETTINGS(SETTING)
    gluDeleteQuadric(q);
    {
        GLint v[4] = {0, 0, 640, 480};
#define PICK(name, call) grec_case(name, 0, 0, 0, 0); call; grec_end();
        LL_PICK_CASES(PICK)
    }
    return 0;
}
