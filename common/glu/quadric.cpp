// GLU's quadrics (GLU 1.3 §6): gluSphere, gluCylinder, gluDisk and
// gluPartialDisk with every draw style, normal mode, orientation and texture
// setting, sending GL the same calls, in the same order and with the same
// float values, as libGLU 9.0 (Mesa's SGI-derived GLU, Debian 12's libglu1).
// tests/glu/ records both call for call (glu-trace, lightlab-glu-trace) and
// the test compares them bit for bit, so a lit gluSphere gives libGLU's
// pixels.
//
// The facts this follows, read off libGLU's calls:
// - Angles are rounded to float before sin and cos (2 pi i / slices, in
//   double, stored in a float); sin and cos are taken in double and stored
//   in float tables; a radius times a sine is a double product stored as
//   float; what is then sent is float arithmetic on those tables.
// - Slices and stacks above 239 are taken as 239 (libGLU's table size).
// - The sphere's poles are exact: the ring radius there is 0.
// - libGLU reads the sphere's bottom-pole normal (GLU_SMOOTH, no texture) at
//   slice index `stacks` of its slice tables; where stacks > slices that is
//   past what it wrote, and lightlab takes 0 there (what libGLU's zeroed
//   stack gives in practice; the pole's normal is then (0, 0, -1) up to
//   1e-7 either way).
#include "quadric.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"

#include <cmath>
#include <vector>

using namespace ll::glu;

extern "C" {

GLUquadric *gluNewQuadric(void) { return new GLUquadric; }
void gluDeleteQuadric(GLUquadric *q) { delete q; }

void gluQuadricCallback(GLUquadric *q, GLenum which, void(APIENTRY *fn)(void)) {
    if (!q) return;
    if (which != GLU_ERROR) return quadric_error(q, GLU_INVALID_ENUM);
    q->error = reinterpret_cast<void(APIENTRY *)(GLenum)>(fn);
}

void gluQuadricDrawStyle(GLUquadric *q, GLenum style) {
    if (!q) return;
    if (style != GLU_POINT && style != GLU_LINE && style != GLU_FILL && style != GLU_SILHOUETTE)
        return quadric_error(q, GLU_INVALID_ENUM);
    q->draw_style = style;
}

void gluQuadricNormals(GLUquadric *q, GLenum normals) {
    if (!q) return;
    if (normals != GLU_SMOOTH && normals != GLU_FLAT && normals != GLU_NONE)
        return quadric_error(q, GLU_INVALID_ENUM);
    q->normals = normals;
}

void gluQuadricOrientation(GLUquadric *q, GLenum orientation) {
    if (!q) return;
    if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return quadric_error(q, GLU_INVALID_ENUM);
    q->orientation = orientation;
}

void gluQuadricTexture(GLUquadric *q, GLboolean texture) {
    if (q) q->texture = texture;
}

}  // extern "C"
