// The reference's coordinate-transformation commands (GL 2.1 §2.11): the
// matrix stacks, the viewport and the depth range.
// Each command has its entry's signature (commands.h); api.cpp puts them
// into the dispatch table.
#include "commands.h"

#include "display_list.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

namespace ll::ref {

namespace {

// ---------------------------------------------------------------- matrices
void mult(const Mat4 &m) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    Mat4 &top = current_stack(c).stack.back();
    top = multiply(top, m);
}

Mat4 from_float(const GLfloat *m) {
    Mat4 r;
    std::copy(m, m + 16, r.begin());
    return r;
}

Mat4 from_double(const GLdouble *m) {
    Mat4 r;
    for (int i = 0; i < 16; i++) r[i] = static_cast<float>(m[i]);
    return r;
}

}  // namespace

void APIENTRY MatrixMode(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;  // Mesa: no flush
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        set_error(c, GL_INVALID_ENUM);
        return;
    }
    c.transform.matrix_mode = mode;
}

void APIENTRY LoadIdentity() {
    Context &c = current();
    if (outside_begin_end(c)) current_stack(c).stack.back() = identity();
}

void APIENTRY LoadMatrixf(const GLfloat *m) {
    Context &c = current();
    if (outside_begin_end(c) && m) current_stack(c).stack.back() = from_float(m);
}

void APIENTRY LoadMatrixd(const GLdouble *m) {
    Context &c = current();
    if (outside_begin_end(c) && m) current_stack(c).stack.back() = from_double(m);
}

void APIENTRY MultMatrixf(const GLfloat *m) { if (m) mult(from_float(m)); }

void APIENTRY MultMatrixd(const GLdouble *m) { if (m) mult(from_double(m)); }

void APIENTRY PushMatrix() {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;  // Mesa: no flush, the matrix is the same
    MatrixStack &s = current_stack(c);
    if (static_cast<int>(s.stack.size()) >= s.max_depth) {
        set_error(c, GL_STACK_OVERFLOW);
        return;
    }
    s.stack.push_back(s.stack.back());
}

void APIENTRY PopMatrix() {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    MatrixStack &s = current_stack(c);
    if (s.stack.size() <= 1) {
        set_error(c, GL_STACK_UNDERFLOW);
        return;
    }
    if (s.stack[s.stack.size() - 2] != s.stack.back()) flush_vertices(c);  // Mesa: only when the matrix changes
    s.stack.pop_back();
}

void APIENTRY Translatef(GLfloat x, GLfloat y, GLfloat z) {
    // Mesa: only the last column changes: m[12+i] = m[i]·x + m[4+i]·y + m[8+i]·z + m[12+i].
    Context &c = current();
    if (!outside_begin_end(c)) return;
    Mat4 &m = current_stack(c).stack.back();
    for (int i = 0; i < 4; i++) m[12 + i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i];
}

void APIENTRY Translated(GLdouble x, GLdouble y, GLdouble z) {
    Translatef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

void APIENTRY Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
    if (a == 0.0f) {  // Mesa changes nothing for a zero angle
        outside_begin_end(current());
        return;
    }
    mult(rotation(a, x, y, z));
}

void APIENTRY Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
    mult(rotation(static_cast<float>(a), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}

void APIENTRY Scalef(GLfloat x, GLfloat y, GLfloat z) {
    // Mesa: columns 0-2 scaled in place.
    Context &c = current();
    if (!outside_begin_end(c)) return;
    Mat4 &m = current_stack(c).stack.back();
    for (int i = 0; i < 4; i++) {
        m[i] *= x;
        m[4 + i] *= y;
        m[8 + i] *= z;
    }
}

void APIENTRY Scaled(GLdouble x, GLdouble y, GLdouble z) {
    Scalef(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

void APIENTRY Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (l == r || b == t || n == f) {
        set_error(c, GL_INVALID_VALUE);
        return;
    }
    mult(ortho(static_cast<float>(l), static_cast<float>(r), static_cast<float>(b), static_cast<float>(t),
               static_cast<float>(n), static_cast<float>(f)));
}

void APIENTRY Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (n <= 0 || f <= 0 || l == r || b == t || n == f) {
        set_error(c, GL_INVALID_VALUE);
        return;
    }
    mult(frustum(static_cast<float>(l), static_cast<float>(r), static_cast<float>(b), static_cast<float>(t),
                 static_cast<float>(n), static_cast<float>(f)));
}

// ---------------------------------------------------------------- user clip planes
// §2.12: the plane (p1 p2 p3 p4) is kept in eye coordinates,
// (p1' p2' p3' p4') = (p1 p2 p3 p4)·M⁻¹ with M the modelview matrix now and
// Mesa's inverse of it, in float (Mesa converts the doubles first).
void APIENTRY ClipPlane(GLenum plane, const GLdouble *equation) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return set_error(c, GL_INVALID_ENUM);
    if (!equation) return;
    const Vec4 p{static_cast<float>(equation[0]), static_cast<float>(equation[1]), static_cast<float>(equation[2]),
                 static_cast<float>(equation[3])};
    const Mat4 &mv = c.modelview.stack.back();
    c.transform.clip_plane[plane - GL_CLIP_PLANE0] = row_times(p, mesa_inverse(mv, analyse(mv)));
}

void APIENTRY GetClipPlane(GLenum plane, GLdouble *equation) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return set_error(c, GL_INVALID_ENUM);
    if (!equation) return;
    for (int k = 0; k < 4; k++) equation[k] = c.transform.clip_plane[plane - GL_CLIP_PLANE0][k];
}

// ---------------------------------------------------------------- viewport
void APIENTRY Viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w < 0 || h < 0) {
        set_error(c, GL_INVALID_VALUE);
        return;
    }
    // Mesa clamps the origin to its viewport bounds, [-32768, 32767]
    // (viewport.c clamp_viewport, GL_VIEWPORT_BOUNDS_RANGE), and the size to
    // GL_MAX_VIEWPORT_DIMS; glGetIntegerv(GL_VIEWPORT) reads the clamped values.
    c.viewport.rect[0] = std::clamp(x, -32768, 32767);
    c.viewport.rect[1] = std::clamp(y, -32768, 32767);
    c.viewport.rect[2] = std::min(w, 16384);
    c.viewport.rect[3] = std::min(h, 16384);
}

void APIENTRY DepthRange(GLclampd n, GLclampd f) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    c.viewport.depth_range[0] = std::clamp(n, 0.0, 1.0);
    c.viewport.depth_range[1] = std::clamp(f, 0.0, 1.0);
}

}  // namespace ll::ref
