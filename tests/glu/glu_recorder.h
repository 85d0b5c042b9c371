/*
 * A recorder for what GLU's quadrics send to GL: immediate mode only. Each
 * rec_* function has the signature of the GL call it stands for and prints
 * one line, floats as exact hex. glu_trace.c defines the GL functions
 * libGLU calls (the program's definitions take precedence over libGL's for
 * libGLU's calls); lightlab_glu_trace.cpp puts these into the dispatch table.
 */
#ifndef LIGHTLAB_GLU_RECORDER_H
#define LIGHTLAB_GLU_RECORDER_H
#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

void APIENTRY grec_Begin(GLenum mode);
void APIENTRY grec_End(void);
void APIENTRY grec_Vertex2f(GLfloat x, GLfloat y);
void APIENTRY grec_Vertex3f(GLfloat x, GLfloat y, GLfloat z);
void APIENTRY grec_Normal3f(GLfloat x, GLfloat y, GLfloat z);
void APIENTRY grec_TexCoord2f(GLfloat s, GLfloat t);
void APIENTRY grec_Translatef(GLfloat x, GLfloat y, GLfloat z);
void APIENTRY grec_Scalef(GLfloat x, GLfloat y, GLfloat z);
/* Prints the quadric settings, then the shape's calls, between "case" and "end". */
void grec_case(const char *shape, GLenum style, GLenum normals, GLenum orientation, GLboolean texture);
void grec_end(void);

#ifdef __cplusplus
}
#endif

/* gluPickMatrix's cases: X(name, call), viewport v. */
#define LL_PICK_CASES(X)                                           \
    X("gluPickMatrix(320, 240, 5, 5)", gluPickMatrix(320, 240, 5, 5, v))           \
    X("gluPickMatrix(17.5, 403.25, 3, 7.5)", gluPickMatrix(17.5, 403.25, 3, 7.5, v)) \
    X("gluPickMatrix(0, 0, 0, 5)", gluPickMatrix(0, 0, 0, 5, v))

/* Every setting a quadric can have, X(style, normals, orientation, texture). */
#define LL_QUADRIC_SETTINGS(X)                              \
    X(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE)          \
    X(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE)           \
    X(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE)           \
    X(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_TRUE)            \
    X(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE)            \
    X(GLU_FILL, GLU_FLAT, GLU_INSIDE, GL_FALSE)             \
    X(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_TRUE)             \
    X(GLU_FILL, GLU_FLAT, GLU_INSIDE, GL_TRUE)              \
    X(GLU_FILL, GLU_NONE, GLU_OUTSIDE, GL_FALSE)            \
    X(GLU_FILL, GLU_NONE, GLU_INSIDE, GL_TRUE)              \
    X(GLU_FILL, GLU_NONE, GLU_INSIDE, GL_FALSE)             \
    X(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE)          \
    X(GLU_LINE, GLU_FLAT, GLU_INSIDE, GL_TRUE)              \
    X(GLU_LINE, GLU_NONE, GLU_OUTSIDE, GL_TRUE)             \
    X(GLU_LINE, GLU_SMOOTH, GLU_INSIDE, GL_TRUE)            \
    X(GLU_LINE, GLU_FLAT, GLU_OUTSIDE, GL_FALSE)            \
    X(GLU_SILHOUETTE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE)    \
    X(GLU_SILHOUETTE, GLU_FLAT, GLU_INSIDE, GL_TRUE)        \
    X(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, GL_FALSE)      \
    X(GLU_SILHOUETTE, GLU_SMOOTH, GLU_INSIDE, GL_TRUE)      \
    X(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE)         \
    X(GLU_POINT, GLU_FLAT, GLU_INSIDE, GL_TRUE)             \
    X(GLU_POINT, GLU_SMOOTH, GLU_INSIDE, GL_FALSE)          \
    X(GLU_POINT, GLU_NONE, GLU_OUTSIDE, GL_TRUE)

#endif
