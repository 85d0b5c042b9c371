/*
 * A GL call recorder for comparing solids. Each rec_* function has the
 * signature of the GL call it stands for and prints one line per call to
 * stdout; a draw prints every vertex it uses, resolved through the current
 * vertex and normal pointers, as exact hex floats. The same recorder runs
 * under freeglut (freeglut_trace.c: the program defines glVertexPointer & co.,
 * which take precedence over libGL's for libglut's calls) and under lightlab
 * (lightlab_trace.cpp: the recorder is put into the dispatch table).
 */
#ifndef LIGHTLAB_TRACE_RECORDER_H
#define LIGHTLAB_TRACE_RECORDER_H
#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

void rec_begin_case(const char *name);
void rec_end_case(void);

void APIENTRY rec_EnableClientState(GLenum array);
void APIENTRY rec_DisableClientState(GLenum array);
void APIENTRY rec_VertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
void APIENTRY rec_NormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr);
void APIENTRY rec_ColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
void APIENTRY rec_TexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr);
void APIENTRY rec_DrawArrays(GLenum mode, GLint first, GLsizei count);
void APIENTRY rec_DrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices);
/* Calls a solid should not make; recorded so that a difference shows. */
void APIENTRY rec_Begin(GLenum mode);
void APIENTRY rec_Other(const char *name);

#ifdef __cplusplus
}
#endif

/* The solids both programs draw, with arguments that reach every branch of
 * freeglut's generators: the lecture's sphere, odd and tiny subdivisions,
 * sizes other than 1 (the cube is scaled in a copy), and calls freeglut
 * rejects without drawing (a sphere of 1 stack, a cone of 0 stacks, a torus
 * of 1 side); the tea set in several sizes in a row, since freeglut keeps the
 * first call's normals (a case name repeated is the same call again). */
/* The sponge's offset: not at the origin, so the arithmetic on it shows. */
static double sponge_offset[3] __attribute__((unused)) = {0.25, -0.5, 0.125};  /* not every includer traces it */

#define LL_TRACE_CASES(X)                       \
    X(glutSolidSphere(1.0, 40, 40))             \
    X(glutSolidSphere(0.5, 40, 40))             \
    X(glutSolidSphere(2.5, 7, 3))               \
    X(glutSolidSphere(1.0, 3, 2))               \
    X(glutSolidSphere(1.0, 40, 1))              \
    X(glutWireSphere(1.0, 10, 6))               \
    X(glutSolidCube(1.0))                       \
    X(glutSolidCube(2.5))                       \
    X(glutWireCube(0.7))                        \
    X(glutSolidCone(1.0, 2.0, 16, 8))           \
    X(glutSolidCone(0.5, 1.5, 5, 1))            \
    X(glutSolidCone(1.0, 2.0, 16, 0))           \
    X(glutWireCone(1.0, 2.0, 8, 3))             \
    X(glutSolidTorus(0.3, 1.0, 12, 24))         \
    X(glutSolidTorus(0.25, 0.75, 3, 2))         \
    X(glutSolidTorus(0.25, 0.75, 1, 8))         \
    X(glutWireTorus(0.2, 0.8, 6, 10))           \
    X(glutSolidTeapot(1.0))                     \
    X(glutSolidTeapot(2.25))                    \
    X(glutSolidTeapot(1.0))                     \
    X(glutWireTeapot(0.5))                      \
    X(glutWireTeapot(1.0))                      \
    X(glutSolidTeacup(1.0))                     \
    X(glutSolidTeacup(2.0))                     \
    X(glutWireTeacup(1.0))                      \
    X(glutSolidTeaspoon(1.0))                   \
    X(glutSolidTeaspoon(0.75))                  \
    X(glutWireTeaspoon(1.5))                    \
    X(glutSolidTetrahedron())                   \
    X(glutWireTetrahedron())                    \
    X(glutSolidOctahedron())                    \
    X(glutWireOctahedron())                     \
    X(glutSolidDodecahedron())                  \
    X(glutWireDodecahedron())                   \
    X(glutSolidIcosahedron())                   \
    X(glutWireIcosahedron())                    \
    X(glutSolidRhombicDodecahedron())           \
    X(glutWireRhombicDodecahedron())            \
    X(glutSolidSierpinskiSponge(0, sponge_offset, 1.0))\
    X(glutSolidSierpinskiSponge(2, sponge_offset, 1.5))\
    X(glutSolidSierpinskiSponge(-1, sponge_offset, 1.0))\
    X(glutWireSierpinskiSponge(1, sponge_offset, 0.75))\
    X(glutSolidCylinder(1.0, 2.0, 12, 4))       \
    X(glutSolidCylinder(0.5, 1.0, 3, 1))        \
    X(glutSolidCylinder(0.5, 1.0, 3, 10))       \
    X(glutSolidCylinder(1.0, 2.0, 12, 0))       \
    X(glutWireCylinder(0.7, 1.5, 8, 3))

#endif
