// Vertex specification (GL 2.1 §2.6-§2.8): a vertex takes the current
// normal and colour with it into the vertex stage; glEnd and the draw
// commands hand the processed vertices to primitive assembly.
#include "pipeline.h"
#include "vertex.h"

#include <cstring>
#include <map>

namespace ll::ref {

namespace {

// Reads component `i` of element `index` of a client array as float.
float fetch(const ClientArray &a, GLint index, int i, int components) {
    const int type_size = a.type == GL_DOUBLE ? 8 : a.type == GL_FLOAT || a.type == GL_INT || a.type == GL_UNSIGNED_INT ? 4
                          : a.type == GL_SHORT || a.type == GL_UNSIGNED_SHORT ? 2 : 1;
    const GLsizei stride = a.stride ? a.stride : components * type_size;
    // The byte offset in 32 bits, wrapping, as draw_llvm.c computes it
    // ("This mul can overflow. Wraparound is ok."): an index past INT_MAX
    // lands where Mesa's does, never 16 GB away.
    const int32_t offset = static_cast<int32_t>(static_cast<uint32_t>(index) * static_cast<uint32_t>(stride));
    const char *p = static_cast<const char *>(a.pointer) + offset + i * type_size;
    switch (a.type) {
    case GL_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    case GL_DOUBLE: { double v; std::memcpy(&v, p, 8); return static_cast<float>(v); }
    case GL_INT: { GLint v; std::memcpy(&v, p, 4); return static_cast<float>(v); }
    case GL_SHORT: { GLshort v; std::memcpy(&v, p, 2); return static_cast<float>(v); }
    case GL_UNSIGNED_BYTE: return static_cast<float>(*reinterpret_cast<const GLubyte *>(p)) / 255.0f;
    case GL_BYTE: return static_cast<float>(*reinterpret_cast<const GLbyte *>(p));
    case GL_UNSIGNED_SHORT: { GLushort v; std::memcpy(&v, p, 2); return static_cast<float>(v) / 65535.0f; }
    case GL_UNSIGNED_INT: { GLuint v; std::memcpy(&v, p, 4); return static_cast<float>(v) / 4294967295.0f; }
    default: return 0;
    }
}

}  // namespace

void track_color_material(Context &ctx) {
    if (!ctx.color_material) return;
    ctx.derived.valid = false;
    const Vec4 &c = ctx.current_color;
    for (int face = 0; face < 2; face++) {
        const GLenum f = ctx.color_material_face;
        if (!(f == GL_FRONT_AND_BACK || (f == GL_FRONT && face == 0) || (f == GL_BACK && face == 1))) continue;
        Material &m = ctx.material[face];
        switch (ctx.color_material_mode) {
        case GL_EMISSION: m.emission = c; break;
        case GL_AMBIENT: m.ambient = c; break;
        case GL_DIFFUSE: m.diffuse = c; break;
        case GL_SPECULAR: m.specular = c; break;
        default: m.ambient = m.diffuse = c; break;  // GL_AMBIENT_AND_DIFFUSE
        }
    }
}

void set_current_color(Context &ctx, const Vec4 &color) {
    ctx.current_color = color;
    track_color_material(ctx);
    if (ctx.color_material && !ctx.in_begin_end) ctx.color_since_draw = true;
}

void submit_vertex(Context &ctx, const Vec4 &position) {
    VertexInput in;
    in.position = position;
    std::memcpy(in.normal, ctx.current_normal, sizeof in.normal);
    in.color = ctx.current_color;
    ctx.begin_vertices.push_back(process_vertex(ctx, in));
}

// §2.8: the enabled normal and colour arrays' element `index` becomes the
// current normal and colour.
static void load_current_values(Context &ctx, GLint index) {
    if (ctx.normal_array.enabled)
        for (int i = 0; i < 3; i++) ctx.current_normal[i] = fetch(ctx.normal_array, index, i, 3);
    if (ctx.color_array.enabled) {
        const int n = ctx.color_array.size;
        Vec4 c{0, 0, 0, 1};
        for (int i = 0; i < n; i++) c[i] = fetch(ctx.color_array, index, i, n);
        set_current_color(ctx, c);
    }
}

void array_element(Context &ctx, GLint index) {
    // §2.8: the current values first, then the vertex array issues the vertex.
    load_current_values(ctx, index);
    if (ctx.vertex_array.enabled) {
        const int n = ctx.vertex_array.size;
        Vec4 p{0, 0, 0, 1};
        for (int i = 0; i < n; i++) p[i] = fetch(ctx.vertex_array, index, i, n);
        submit_vertex(ctx, p);
    }
}

void draw_indices(Context &ctx, GLenum mode, const std::vector<GLint> &indices) {
    // §2.8 leaves the current normal undefined after a draw from a normal
    // array; Mesa 22.3 leaves it as it was (measured by lightlab-fuzz: a
    // glutSolidSphere, then glBegin with no glNormal). So does the reference.
    struct KeepNormal {
        Context &ctx;
        float saved[3];
        ~KeepNormal() { std::memcpy(ctx.current_normal, saved, sizeof saved); }
    } keep{ctx, {ctx.current_normal[0], ctx.current_normal[1], ctx.current_normal[2]}};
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
    assemble(ctx, mode, verts);
}

}  // namespace ll::ref
