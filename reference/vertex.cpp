// Vertex specification (GL 2.1 §2.6-§2.8): a vertex takes the current
// normal and colour with it into the vertex stage; glEnd and the draw
// commands hand the processed vertices to primitive assembly.
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"
#include "explain.h"

#include <algorithm>
#include <cstring>
#include <map>

namespace ll::ref {

namespace {

// Reads component `i` of element `index` of a client array as float. A
// colour or normal array (`normalized`) maps its integers to [0, 1] or
// [-1, 1]: unsigned c / (2^b - 1); signed (2c + 1) / (2^b - 1) by GL 2.1's
// Table 2.9, or, with quirk signed-array-normalization, max(c / (2^(b-1) -
// 1), -1) as Mesa's llvmpipe does (GL 4.2's rule; measured: a GL_BYTE colour
// of 33 is 66/255 on llvmpipe, 67/255 by GL 2.1; Mesa's glColor3b keeps GL
// 2.1's).
float snorm(double c, double max) {
    if (quirk(QuirkId::SignedArrayNormalization)) {
        const float q = std::max(static_cast<float>(c) * (1.0f / static_cast<float>(max)), -1.0f);
        if (q != static_cast<float>((2 * c + 1) / (2 * max + 1))) quirk_applied(QuirkId::SignedArrayNormalization);
        return q;
    }
    return static_cast<float>((2 * c + 1) / (2 * max + 1));
}
float fetch(const ClientArray &a, GLint index, int i, int components, bool normalized = false) {
    const int type_size = array_type_size(a.type);
    const GLsizei stride = a.stride ? a.stride : components * type_size;
    // The byte offset in 32 bits, wrapping, as draw_llvm.c computes it
    // ("This mul can overflow. Wraparound is ok."): an index past INT_MAX
    // lands where Mesa's does, never 16 GB away.
    const int32_t offset = static_cast<int32_t>(static_cast<uint32_t>(index) * static_cast<uint32_t>(stride));
    const char *p = static_cast<const char *>(a.pointer) + offset + i * type_size;
    switch (a.type) {
    case GL_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    case GL_DOUBLE: { double v; std::memcpy(&v, p, 8); return static_cast<float>(v); }
    case GL_INT: {
        GLint v;
        std::memcpy(&v, p, 4);
        return normalized ? snorm(v, 2147483647.0) : static_cast<float>(v);
    }
    case GL_SHORT: {
        GLshort v;
        std::memcpy(&v, p, 2);
        return normalized ? snorm(v, 32767.0) : static_cast<float>(v);
    }
    case GL_UNSIGNED_BYTE: return static_cast<float>(*reinterpret_cast<const GLubyte *>(p)) / 255.0f;
    case GL_BYTE: {
        const GLbyte v = *reinterpret_cast<const GLbyte *>(p);
        return normalized ? snorm(v, 127.0) : static_cast<float>(v);
    }
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, p, 2); return static_cast<float>(v) / 65535.0f; }
    case GL_UNSIGNED_INT: { GLuint v; std::memcpy(&v, p, 4); return static_cast<float>(v) / 4294967295.0f; }
    default: return 0;
    }
}

}  // namespace

void track_color_material(Context &ctx) {
    if (!ctx.lighting.color_material) return;
    ctx.derived.valid = false;
    const Vec4 &c = ctx.current.color;
    for (int face = 0; face < 2; face++) {
        const GLenum f = ctx.lighting.color_material_face;
        if (!(f == GL_FRONT_AND_BACK || (f == GL_FRONT && face == 0) || (f == GL_BACK && face == 1))) continue;
        Material &m = ctx.lighting.material[face];
        switch (ctx.lighting.color_material_mode) {
        case GL_EMISSION: m.emission = c; break;
        case GL_AMBIENT: m.ambient = c; break;
        case GL_DIFFUSE: m.diffuse = c; break;
        case GL_SPECULAR: m.specular = c; break;
        default: m.ambient = m.diffuse = c; break;  // GL_AMBIENT_AND_DIFFUSE
        }
    }
}

void set_current_color(Context &ctx, const Vec4 &color) {
    ctx.current.color = color;
    track_color_material(ctx);
    if (ctx.lighting.color_material && !ctx.in_begin_end) ctx.color_since_draw = true;
}

void submit_vertex(Context &ctx, const Vec4 &position) {
    VertexInput in;
    in.position = position;
    std::memcpy(in.normal, ctx.current.normal, sizeof in.normal);
    in.color = ctx.current.color;
    ctx.begin_vertices.push_back(process_vertex(ctx, in));
}

// §2.8: the enabled normal and colour arrays' element `index` becomes the
// current normal and colour.
static void load_current_values(Context &ctx, GLint index) {
    if (ctx.array.normal.enabled)
        for (int i = 0; i < 3; i++) ctx.current.normal[i] = fetch(ctx.array.normal, index, i, 3, true);
    if (ctx.array.color.enabled) {
        const int n = ctx.array.color.size;
        Vec4 c{0, 0, 0, 1};
        for (int i = 0; i < n; i++) c[i] = fetch(ctx.array.color, index, i, n, true);
        set_current_color(ctx, c);
    }
}

void array_element(Context &ctx, GLint index) {
    // §2.8: the current values first, then the vertex array issues the vertex.
    load_current_values(ctx, index);
    if (ctx.array.vertex.enabled) {
        const int n = ctx.array.vertex.size;
        Vec4 p{0, 0, 0, 1};
        for (int i = 0; i < n; i++) p[i] = fetch(ctx.array.vertex, index, i, n);
        if (explaining()) explain_array_index(index);
        submit_vertex(ctx, p);
        if (explaining()) explain_array_index(-1);
    }
}

void draw_indices(Context &ctx, GLenum mode, const std::vector<GLint> &indices) {
    // §2.8 leaves the current normal undefined after a draw from a normal
    // array; Mesa 22.3 leaves it as it was (measured by lightlab-fuzz: a
    // glutSolidSphere, then glBegin with no glNormal). So does the reference.
    struct KeepNormal {
        Context &ctx;
        float saved[3];
        ~KeepNormal() { std::memcpy(ctx.current.normal, saved, sizeof saved); }
    } keep{ctx, {ctx.current.normal[0], ctx.current.normal[1], ctx.current.normal[2]}};
    // The vertex stage runs once per distinct index (its result only depends
    // on the index), then assembly sees the vertices in index order.
    std::map<GLint, ProcessedVertex> cache;
    std::vector<ProcessedVertex> verts;
    verts.reserve(indices.size());
    for (GLint index : indices) {
        auto it = cache.find(index);
        if (it == cache.end()) {
            ctx.begin_vertices.clear();
            array_element(ctx, index);
            if (ctx.begin_vertices.empty()) return;  // no vertex array: nothing drawn
            it = cache.emplace(index, ctx.begin_vertices.back()).first;
        } else {
            load_current_values(ctx, index);  // the current values still follow the arrays
        }
        verts.push_back(it->second);
    }
    ctx.begin_vertices.clear();
    ctx.draw_color_constant = unlit_constant_color(ctx, ctx.array.color.enabled);
    end_draw_call(ctx);  // an array draw is a call of its own
    assemble(ctx, mode, verts);
    end_draw_call(ctx);
}

namespace {

// GL_LINE_LOOP's section, drawn when a new attribute ends it.
// GL 2.1 (--reference spec): a loop is the same whole or in parts;
// it is drawn at glEnd.
// Mesa's vbo (vbo_exec_wrap_buffers, vbo_copy_vertices), measured
// on Mesa 22.3: the buffered section is drawn as a strip, and the
// loop's first vertex and one more are copied into the next section.
// A section that is still the loop's beginning (all of it copied:
// one or two vertices) stays the beginning, not drawn yet. A
// later one starts with the loop's first vertex, not drawn with it;
// the vertex copied after it is the section's last but one: quirk
// line-loop-loses-vertex (§2.6.1 joins each vertex to the next).
void wrap_line_loop(Context &ctx, bool was_constant) {
    if (!quirk(QuirkId::LineLoopLosesVertex)) return;
    std::vector<ProcessedVertex> &v = ctx.begin_vertices;
    const int k = static_cast<int>(v.size());
    std::vector<ProcessedVertex> now, kept;
    if (ctx.loop_section_begin) {
        kept.push_back(v[0]);
        if (k >= 2) kept.push_back(v[k - 1]);
        ctx.loop_section_begin = static_cast<int>(kept.size()) == k;
        if (!ctx.loop_section_begin) now = v;  // else drawn later, with the rest (measured: not twice)
    } else {
        now.assign(v.begin() + 1, v.end());
        const int count = k - 1;
        if (count >= 1) kept.push_back(v[0]);
        if (count >= 2) kept.push_back(v[k - 2]);
        if (count >= 1 && !(v[k - 1].clip == kept.back().clip)) quirk_applied(QuirkId::LineLoopLosesVertex);
    }
    v.swap(kept);
    draw_quad_batch(ctx);
    ctx.draw_color_constant = was_constant;
    assemble(ctx, GL_LINE_STRIP, now);
    end_draw_call(ctx);
}

// Which of the k buffered vertices are drawn when the section ends, and
// which the rest of the primitive still needs (as vbo_copy_vertices copies
// them): [0, drawn) drawn now, then v[keep_from...] kept, v[0] before them
// when keep_first (fans, polygons).
struct Wrap {
    int drawn = 0, keep_from = 0, keep_count = 0;
    bool keep_first = false;
};

bool wrap_of(GLenum mode, int k, Wrap &w) {
    w = Wrap{k, k, 0, false};
    switch (mode) {
    case GL_POINTS: break;
    case GL_LINES: w.drawn = k - k % 2; w.keep_from = w.drawn; w.keep_count = k % 2; break;
    case GL_TRIANGLES: w.drawn = k - k % 3; w.keep_from = w.drawn; w.keep_count = k % 3; break;
    case GL_QUADS: w.drawn = k - k % 4; w.keep_from = w.drawn; w.keep_count = k % 4; break;
    case GL_LINE_STRIP: w.keep_from = k - 1; w.keep_count = 1; break;
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP:
        // An even count drawn keeps the facing of the triangles that follow.
        w.drawn = k - k % 2;
        w.keep_from = std::max(0, w.drawn - 2);
        w.keep_count = k - w.keep_from;
        break;
    case GL_TRIANGLE_FAN:
    case GL_POLYGON:
        w.keep_first = k > 1;
        w.keep_from = k - 1;
        w.keep_count = 1;
        break;
    default: return false;
    }
    return true;
}

}  // namespace

void attribute_in_begin_end(Context &ctx, unsigned attribute) {
    if (ctx.vertex_format & attribute) return;
    const bool was_constant = unlit_constant_color(ctx, ctx.vertex_format & kFormatColor);
    ctx.vertex_format |= attribute;
    // Mesa's vbo_exec_wrap_upgrade_vertex: with vertices already buffered,
    // a new attribute in the vertex format ends the draw there. The whole
    // primitives so far are drawn (with the old format: a constant colour
    // stays constant) and the vertices the rest still needs are copied
    // into the new one, as vbo_copy_vertices copies them.
    std::vector<ProcessedVertex> &v = ctx.begin_vertices;
    const int k = static_cast<int>(v.size());
    if (k == 0) return;
    if (ctx.begin_mode == GL_LINE_LOOP) return wrap_line_loop(ctx, was_constant);
    Wrap w;
    if (!wrap_of(ctx.begin_mode, k, w)) return;
    std::vector<ProcessedVertex> now(v.begin(), v.begin() + w.drawn), kept;
    if (w.keep_first) kept.push_back(v[0]);
    kept.insert(kept.end(), v.begin() + w.keep_from, v.begin() + w.keep_from + w.keep_count);
    v.swap(kept);
    if (ctx.begin_mode == GL_QUADS) {
        ctx.quad_batch.insert(ctx.quad_batch.end(), now.begin(), now.end());
        ctx.quad_batch_color_constant = was_constant;
        draw_quad_batch(ctx);
        end_draw_call(ctx);
        return;
    }
    draw_quad_batch(ctx);
    ctx.draw_color_constant = was_constant;
    assemble(ctx, ctx.begin_mode, now);
    end_draw_call(ctx);
}

void flush_vertices(Context &ctx) {
    ctx.vertex_format = 0;
    draw_quad_batch(ctx);
    end_draw_call(ctx);
}

void end_draw_call(Context &ctx) { ctx.draw_offset = Context::DrawOffset::Undecided; }

void draw_quad_batch(Context &ctx) {
    if (ctx.quad_batch.empty()) return;
    std::vector<ProcessedVertex> batch;
    batch.swap(ctx.quad_batch);
    ctx.draw_color_constant = ctx.quad_batch_color_constant;
    assemble(ctx, GL_QUADS, batch);
}

bool unlit_constant_color(const Context &ctx, bool color_per_vertex) {
    // Without lighting and without a colour per vertex, every vertex has the
    // current colour, and GL's interpolation of a constant is that constant.
    // Mesa computes it so: its fixed-function fragment shader then reads the
    // current colour as a constant (ff_fragment_shader.cpp, get_gl_Color)
    // instead of interpolating c·(1/w) and multiplying by w, which can give
    // 0.49999997 for 0.5 and so 127 for 128 (lightlab-fuzz seeds 19, 72).
    return !ctx.lighting.enabled && !color_per_vertex;
}

int array_type_size(GLenum type) {
    switch (type) {
    case GL_DOUBLE: return 8;
    case GL_FLOAT: case GL_INT: case GL_UNSIGNED_INT: return 4;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    default: return 1;
    }
}

std::vector<GLint> element_indices(GLsizei count, GLenum type, const GLvoid *indices) {
    std::vector<GLint> idx(static_cast<size_t>(count));
    for (GLsizei i = 0; i < count; i++)
        idx[i] = type == GL_UNSIGNED_BYTE    ? static_cast<const GLubyte *>(indices)[i]
                 : type == GL_UNSIGNED_SHORT ? static_cast<const GLushort *>(indices)[i]
                                             : static_cast<GLint>(static_cast<const GLuint *>(indices)[i]);
    return idx;
}

}  // namespace ll::ref
