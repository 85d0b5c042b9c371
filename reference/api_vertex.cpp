// The reference's vertex commands (GL 2.1 §2.6-§2.8, §2.10): glBegin/glEnd,
// every form of glVertex, glNormal, glColor and glTexCoord, glRect, and the
// vertex arrays.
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

// ---------------------------------------------------------------- vertices
void APIENTRY Normal3f(GLfloat x, GLfloat y, GLfloat z) {
    Context &c = current();
    if (c.in_begin_end) attribute_in_begin_end(c, kFormatNormal);
    c.current.normal[0] = x;
    c.current.normal[1] = y;
    c.current.normal[2] = z;
}

void APIENTRY Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    Context &c = current();
    if (c.in_begin_end) attribute_in_begin_end(c, kFormatColor);
    set_current_color(c, {r, g, b, a});
}

namespace {

void vertex(const Vec4 &p) {
    Context &c = current();
    if (!c.in_begin_end) return;  // §2.6.3: outside Begin/End a vertex is undefined; draw nothing
    submit_vertex(c, p);
}

bool valid_mode(GLenum mode) { return mode <= GL_POLYGON; }

// GL 3.2's adjacency primitives and patches: valid enums Mesa accepts in a
// compatibility context; the reference does not draw them.
bool newer_mode(GLenum mode) { return mode > GL_POLYGON && mode <= 0x000E; }

}  // namespace

void APIENTRY Begin(GLenum mode) {
    Context &c = current();
    if (c.in_begin_end) return set_error(c, GL_INVALID_OPERATION);
    if (newer_mode(mode)) unsupported("glBegin(" + enum_name(mode) + ")");
    if (!valid_mode(mode)) return set_error(c, GL_INVALID_ENUM);
    // A batch of GL_QUADS waiting for more (see End) is drawn first when
    // this primitive cannot join it.
    if (mode != GL_QUADS || c.quad_batch.size() % 4 != 0) draw_quad_batch(c);
    apply_pending_material(c);
    c.in_begin_end = true;
    c.loop_section_begin = true;
    c.begin_mode = mode;
    c.begin_vertices.clear();
}

void APIENTRY End() {
    Context &c = current();
    if (!c.in_begin_end) return set_error(c, GL_INVALID_OPERATION);
    c.in_begin_end = false;
    const bool constant = unlit_constant_color(c, c.vertex_format & kFormatColor);
    if (c.begin_mode == GL_QUADS) {
        // Mesa's vbo merges consecutive glBegin(GL_QUADS)/glEnd into one
        // draw until something flushes it, and whether any of that draw's
        // vertices needs clipping decides how each quad is split
        // (primitive.cpp): so the reference waits for the whole draw.
        if (!c.quad_batch.empty() && c.quad_batch_color_constant != constant) draw_quad_batch(c);
        c.quad_batch.insert(c.quad_batch.end(), c.begin_vertices.begin(), c.begin_vertices.end());
        c.quad_batch_color_constant = constant;
        c.begin_vertices.clear();
        return;
    }
    std::vector<ProcessedVertex> v;
    v.swap(c.begin_vertices);
    c.draw_color_constant = constant;
    if (c.begin_mode == GL_LINE_LOOP && !c.loop_section_begin) {
        // The rest of a loop split by attribute_in_begin_end (its first
        // vertex in front, not drawn there), then its closing segment.
        if (v.empty()) return;
        v.push_back(v[0]);
        v.erase(v.begin());
        return assemble(c, GL_LINE_STRIP, v);
    }
    assemble(c, c.begin_mode, v);
}

// ---------------------------------------------------------------- the other forms
// glVertex, glNormal and glColor take 2, 3 or 4 components of six types,
// as arguments or as a vector (GL 2.1 §2.7): each form converts to float and
// calls the float form above. A colour or normal of an integer type maps to
// [0, 1] or [-1, 1] as Table 2.9 says; a vertex's integers convert as they
// are. The arithmetic is Mesa's (macros.h: a multiply by the reciprocal, in
// float), so the current values read back are Mesa's to the bit
// (tests/conformance/vertex-forms.c).
namespace {

float norm(GLubyte c) { return static_cast<float>(c) / 255.0f; }                    // c / (2^8 - 1)
float norm(GLbyte c) { return (2.0f * c + 1.0f) * (1.0f / 255.0f); }                 // (2c + 1) / (2^8 - 1)
float norm(GLushort c) { return static_cast<float>(c) * (1.0f / 65535.0f); }         // c / (2^16 - 1)
float norm(GLshort c) { return (2.0f * c + 1.0f) * (1.0f / 65535.0f); }              // (2c + 1) / (2^16 - 1)
float norm(GLuint c) { return static_cast<float>(c * (1.0 / 4294967295.0)); }        // c / (2^32 - 1)
float norm(GLint c) { return static_cast<float>((2.0 * c + 1.0) * (1.0 / 4294967295.0)); }  // (2c + 1) / (2^32 - 1)
float norm(GLdouble c) { return static_cast<float>(c); }

template <class T> float as_float(T c) { return static_cast<float>(c); }

}  // namespace

#define LL_VERTEX_FORMS(S, T)                                                                                  \
    void APIENTRY Vertex2##S(T x, T y) { vertex({as_float(x), as_float(y), 0, 1}); }                          \
    void APIENTRY Vertex3##S(T x, T y, T z) { vertex({as_float(x), as_float(y), as_float(z), 1}); }           \
    void APIENTRY Vertex4##S(T x, T y, T z, T w) { vertex({as_float(x), as_float(y), as_float(z), as_float(w)}); } \
    void APIENTRY Vertex2##S##v(const T *v) { if (v) Vertex2##S(v[0], v[1]); }                                \
    void APIENTRY Vertex3##S##v(const T *v) { if (v) Vertex3##S(v[0], v[1], v[2]); }                          \
    void APIENTRY Vertex4##S##v(const T *v) { if (v) Vertex4##S(v[0], v[1], v[2], v[3]); }

LL_VERTEX_FORMS(s, GLshort)
LL_VERTEX_FORMS(i, GLint)
LL_VERTEX_FORMS(f, GLfloat)
LL_VERTEX_FORMS(d, GLdouble)
#undef LL_VERTEX_FORMS

#define LL_NORMAL_FORMS(S, T)                                                                                  \
    void APIENTRY Normal3##S(T x, T y, T z) { Normal3f(norm(x), norm(y), norm(z)); }                          \
    void APIENTRY Normal3##S##v(const T *v) { if (v) Normal3##S(v[0], v[1], v[2]); }

LL_NORMAL_FORMS(b, GLbyte)
LL_NORMAL_FORMS(s, GLshort)
LL_NORMAL_FORMS(i, GLint)
LL_NORMAL_FORMS(d, GLdouble)
#undef LL_NORMAL_FORMS
void APIENTRY Normal3fv(const GLfloat *v) { if (v) Normal3f(v[0], v[1], v[2]); }

// A three-component colour has alpha 1 (§2.7).
#define LL_COLOR_FORMS(S, T)                                                                                   \
    void APIENTRY Color3##S(T r, T g, T b) { Color4f(norm(r), norm(g), norm(b), 1.0f); }                      \
    void APIENTRY Color4##S(T r, T g, T b, T a) { Color4f(norm(r), norm(g), norm(b), norm(a)); }              \
    void APIENTRY Color3##S##v(const T *v) { if (v) Color3##S(v[0], v[1], v[2]); }                            \
    void APIENTRY Color4##S##v(const T *v) { if (v) Color4##S(v[0], v[1], v[2], v[3]); }

LL_COLOR_FORMS(b, GLbyte)
LL_COLOR_FORMS(ub, GLubyte)
LL_COLOR_FORMS(s, GLshort)
LL_COLOR_FORMS(us, GLushort)
LL_COLOR_FORMS(i, GLint)
LL_COLOR_FORMS(ui, GLuint)
LL_COLOR_FORMS(d, GLdouble)
#undef LL_COLOR_FORMS
void APIENTRY Color3f(GLfloat r, GLfloat g, GLfloat b) { Color4f(r, g, b, 1.0f); }
void APIENTRY Color3fv(const GLfloat *v) { if (v) Color4f(v[0], v[1], v[2], 1.0f); }
void APIENTRY Color4fv(const GLfloat *v) { if (v) Color4f(v[0], v[1], v[2], v[3]); }

namespace {

// Texture coordinates: s, t, r, q, with the missing ones 0, 0, 1 (§2.7).
void texcoord(float s, float t, float r, float q) {
    Context &c = current();
    if (c.in_begin_end) attribute_in_begin_end(c, kFormatTexCoord);
    c.current.texcoord = {s, t, r, q};
}

// §2.10: glRect(x1, y1, x2, y2) is exactly glBegin(GL_POLYGON); glVertex2(x1,
// y1); glVertex2(x2, y1); glVertex2(x2, y2); glVertex2(x1, y2); glEnd().
// Quirk rect-as-quads: Mesa 22.3 begins GL_QUADS instead (measured by
// lightlab-fuzz: a flat-shaded rect takes its last corner's colour).
GLenum rect_mode() {
    if (!quirk(QuirkId::RectAsQuads)) return GL_POLYGON;
    if (current().lighting.shade_model == GL_FLAT && current().lighting.enabled) quirk_applied(QuirkId::RectAsQuads);
    return GL_QUADS;
}

}  // namespace

#define LL_TEXCOORD_FORMS(S, T)                                                                                \
    void APIENTRY TexCoord1##S(T s) { texcoord(as_float(s), 0, 0, 1); }                                       \
    void APIENTRY TexCoord2##S(T s, T t) { texcoord(as_float(s), as_float(t), 0, 1); }                        \
    void APIENTRY TexCoord3##S(T s, T t, T r) { texcoord(as_float(s), as_float(t), as_float(r), 1); }         \
    void APIENTRY TexCoord4##S(T s, T t, T r, T q) { texcoord(as_float(s), as_float(t), as_float(r), as_float(q)); } \
    void APIENTRY TexCoord1##S##v(const T *v) { if (v) TexCoord1##S(v[0]); }                                  \
    void APIENTRY TexCoord2##S##v(const T *v) { if (v) TexCoord2##S(v[0], v[1]); }                            \
    void APIENTRY TexCoord3##S##v(const T *v) { if (v) TexCoord3##S(v[0], v[1], v[2]); }                      \
    void APIENTRY TexCoord4##S##v(const T *v) { if (v) TexCoord4##S(v[0], v[1], v[2], v[3]); }

LL_TEXCOORD_FORMS(s, GLshort)
LL_TEXCOORD_FORMS(i, GLint)
LL_TEXCOORD_FORMS(f, GLfloat)
LL_TEXCOORD_FORMS(d, GLdouble)
#undef LL_TEXCOORD_FORMS

#define LL_RECT_FORMS(S, T)                                                                                    \
    void APIENTRY Rect##S(T x1, T y1, T x2, T y2) {                                                            \
        Context &c = current();                                                                                \
        if (c.in_begin_end) return set_error(c, GL_INVALID_OPERATION);                                         \
        Begin(rect_mode());                                                                                    \
        Vertex2f(as_float(x1), as_float(y1));                                                                  \
        Vertex2f(as_float(x2), as_float(y1));                                                                  \
        Vertex2f(as_float(x2), as_float(y2));                                                                  \
        Vertex2f(as_float(x1), as_float(y2));                                                                  \
        End();                                                                                                 \
    }                                                                                                          \
    void APIENTRY Rect##S##v(const T *a, const T *b) { if (a && b) Rect##S(a[0], a[1], b[0], b[1]); }

LL_RECT_FORMS(s, GLshort)
LL_RECT_FORMS(i, GLint)
LL_RECT_FORMS(f, GLfloat)
LL_RECT_FORMS(d, GLdouble)
#undef LL_RECT_FORMS

// ---------------------------------------------------------------- arrays
namespace {

bool valid_type(GLenum t, bool allow_ubyte) {
    return t == GL_FLOAT || t == GL_DOUBLE || t == GL_INT || t == GL_SHORT || (allow_ubyte && t == GL_UNSIGNED_BYTE) ||
           t == GL_BYTE;
}

}  // namespace

void APIENTRY VertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (size < 2 || size > 4 || stride < 0) return set_error(c, GL_INVALID_VALUE);
    if (!valid_type(type, false) || type == GL_BYTE) return set_error(c, GL_INVALID_ENUM);
    c.array.vertex = {c.array.vertex.enabled, size, type, stride, ptr};
}

void APIENTRY NormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (stride < 0) return set_error(c, GL_INVALID_VALUE);
    if (!valid_type(type, false)) return set_error(c, GL_INVALID_ENUM);
    c.array.normal = {c.array.normal.enabled, 3, type, stride, ptr};
}

void APIENTRY ColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (size < 3 || size > 4 || stride < 0) return set_error(c, GL_INVALID_VALUE);
    if (!valid_type(type, true) && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
        return set_error(c, GL_INVALID_ENUM);
    c.array.color = {c.array.color.enabled, size, type, stride, ptr};
}

void APIENTRY TexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (size < 1 || size > 4 || stride < 0) return set_error(c, GL_INVALID_VALUE);
    if (!valid_type(type, false) || type == GL_BYTE) return set_error(c, GL_INVALID_ENUM);
    c.array.texcoord = {c.array.texcoord.enabled, size, type, stride, ptr};
}

namespace {

ClientArray *client_array(Context &c, GLenum array) {
    switch (array) {
    case GL_VERTEX_ARRAY: return &c.array.vertex;
    case GL_NORMAL_ARRAY: return &c.array.normal;
    case GL_COLOR_ARRAY: return &c.array.color;
    case GL_TEXTURE_COORD_ARRAY: return &c.array.texcoord;
    case GL_INDEX_ARRAY: case GL_EDGE_FLAG_ARRAY:
        unsupported("glEnableClientState(" + enum_name(array) + ")");
    default: return nullptr;
    }
}

}  // namespace

void APIENTRY EnableClientState(GLenum array) {
    if (!outside_begin_end(current())) return;
    if (ClientArray *a = client_array(current(), array)) a->enabled = true;
    else set_error(current(), GL_INVALID_ENUM);
}

void APIENTRY DisableClientState(GLenum array) {
    if (!outside_begin_end(current())) return;
    if (ClientArray *a = client_array(current(), array)) a->enabled = false;
    else set_error(current(), GL_INVALID_ENUM);
}

void APIENTRY DrawArrays(GLenum mode, GLint first, GLsizei count) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (newer_mode(mode)) unsupported("glDrawArrays(" + enum_name(mode) + ")");
    if (!valid_mode(mode)) return set_error(c, GL_INVALID_ENUM);
    // GL 2.1 §2.8 errs on a negative count only (a negative first is GL
    // 3's error; Mesa's draw.c takes it too).
    if (count < 0) return set_error(c, GL_INVALID_VALUE);
    // With no vertex array no vertex is specified (§2.8): nothing to draw,
    // and nothing to allocate for a count of 10^9.
    apply_pending_material(c);
    if (!c.array.vertex.enabled) return;
    // first + i wraps at 2^32 as Mesa's 32-bit index does (draw_llvm.c),
    // never as signed overflow.
    std::vector<GLint> idx(count);
    for (GLsizei i = 0; i < count; i++)
        idx[i] = static_cast<GLint>(static_cast<uint32_t>(first) + static_cast<uint32_t>(i));
    draw_indices(c, mode, idx);
}

void APIENTRY DrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (newer_mode(mode)) unsupported("glDrawElements(" + enum_name(mode) + ")");
    if (!valid_mode(mode)) return set_error(c, GL_INVALID_ENUM);
    if (count < 0) return set_error(c, GL_INVALID_VALUE);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
        return set_error(c, GL_INVALID_ENUM);
    apply_pending_material(c);
    if (!indices || !c.array.vertex.enabled) return;
    draw_indices(c, mode, element_indices(count, type, indices));
}

}  // namespace ll::ref
