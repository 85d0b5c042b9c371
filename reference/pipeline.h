// The stages' interfaces, in pipeline order. Each is one file.
#pragma once

#include "context.h"

namespace ll::ref {

// vertex.cpp → transform.cpp + lighting.cpp: one vertex through the vertex
// stage, with the current normal and colour it was given.
struct VertexInput {
    Vec4 position;     // object coordinates
    float normal[3];
    Vec4 color;        // the current colour (GL_COLOR_MATERIAL and unlit colour)
};
ProcessedVertex process_vertex(Context &ctx, const VertexInput &in);
// transform.cpp: the state the vertex stage and the clipper derive from
// the GL state, recomputed after a state change.
const Derived &derive(Context &ctx);

// lighting.cpp (§2.14.1): the lit colour of one face, from the state `d`
// derived for this vertex. `eye` and `normal` are in lighting space, the
// normal already flipped for the back face; `secondary` receives the
// specular term when GL_SEPARATE_SPECULAR_COLOR is on (else it is zero).
// GL_COLOR_MATERIAL has already written the current colour into the material.
// With `terms` (--explain), each term is kept there as it is computed;
// `material`, when given, stands for the face's material (--shading phong:
// the one at a fragment, whose tracked properties are interpolated).
struct FaceTerms;
void light_vertex(const Context &ctx, const Derived &d, const Vec4 &eye, const float normal[3], int face,
                  Vec4 &primary, Vec4 &secondary, FaceTerms *terms = nullptr, const Material *material = nullptr);

// primitive.cpp (§2.6.1): a glBegin/glEnd batch or a glDrawArrays/Elements
// call, split into points, lines and triangles.
void assemble(Context &ctx, GLenum mode, const std::vector<ProcessedVertex> &v);

// api_raster.cpp: draws the bitmaps Mesa keeps back (quirk bitmap-cache)
// with the state of now; nothing when there are none. Every draw, clear,
// read-back and flush calls it first.
void flush_bitmap_cache(Context &ctx);
// Notes the per-fragment state as Mesa hands it to llvmpipe (at a draw,
// after flush_bitmap_cache): what bitmaps collected later are drawn with.
void validate_fragment_state(Context &ctx);

// clip.cpp (§2.12): the user clip planes (in clip coordinates) the
// clipper uses while one of these lives: assemble() and glRasterPos make one
// for the draw; with none, only the view volume clips.
class UserClipPlanes {
public:
    explicit UserClipPlanes(const std::vector<Vec4> &planes);
    ~UserClipPlanes();
    UserClipPlanes(const UserClipPlanes &) = delete;
    UserClipPlanes &operator=(const UserClipPlanes &) = delete;

private:
    const std::vector<Vec4> *previous_;
};

// clip.cpp (§2.12): the parts of a primitive inside the view volume. A
// triangle becomes a convex polygon of 0, 3 or more vertices. With
// edge_flags (one per vertex: is the edge from it to the next drawn in
// glPolygonMode GL_LINE?), they are carried to the clipped polygon.
std::vector<ProcessedVertex> clip_polygon(const std::vector<ProcessedVertex> &poly,
                                          std::vector<bool> *edge_flags = nullptr);
bool clip_line(ProcessedVertex &a, ProcessedVertex &b);
bool point_inside(const ProcessedVertex &v);

// raster.cpp, raster_lines.cpp (§2.11.1, §3.3-§3.5): window coordinates and fragments.
struct WindowVertex {
    float x, y, z;     // window coordinates, y measured downwards from the top row
    float inv_w;       // 1/w_c, for perspective-correct interpolation
    Vec4 color[2];     // primary colour, [0] front, [1] back
    Vec4 secondary[2]; // secondary colour (separate specular), front and back
    float fog;         // the fog coordinate (§3.10)
    int record = -1;   // --explain: the vertex's record (explain.h)
    float lit_position[3], lit_normal[3];  // --shading phong (ProcessedVertex's)
    Vec4 lit_color;
};
// --shading phong: each fragment of a lit, smooth-shaded triangle is lit by
// light_vertex itself, at the perspective-correct interpolation of its
// vertices' lighting-space position and normal (the normal renormalised),
// when the context's Config::phong asks.
WindowVertex to_window(const Context &ctx, const ProcessedVertex &v);
// A filled triangle: facing, culling and two-sided colour are decided here,
// on the snapped vertices, as llvmpipe decides them. `flat`: every vertex
// already carries the provoking vertex's colours.
void raster_triangle(Context &ctx, const WindowVertex &a, const WindowVertex &b, const WindowVertex &c, bool flat);
// Lines and points use colour set `face` (0 front, 1 back).
void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, int face);
void raster_point(Context &ctx, const WindowVertex &p, int face);
// True when fragments need the secondary colour summed in (§3.9).
bool uses_secondary(const Context &ctx);

// §3.5.5: r·units, the offset's constant part, with r = 2/(2^24 − 1) as
// llvmpipe and Mesa's draw module take it for a 24-bit depth buffer.
inline float polygon_offset_units(const Context &ctx) {
    return static_cast<float>(static_cast<double>(ctx.polygon.offset_units) * (2.0 / 16777215.0));
}
// Any of the three offset enables: Mesa then hands the offset to llvmpipe.
inline bool any_polygon_offset(const Context &ctx) {
    return ctx.polygon.offset_fill || ctx.polygon.offset_line || ctx.polygon.offset_point;
}

// fragment.cpp (§4.1): depth test, blending, masks, then the write.
// (x, y) is the pixel with y counted from the top row; depth is 24-bit.
void fragment(Context &ctx, int x, int y, uint32_t depth, const Vec4 &color);

// display_list.cpp (§5.4): glCallLists' n names of `type`, before the list
// base is added; none for a type GL rejects (GL_INVALID_ENUM). The GLSL
// Phong program (common/teach/phong_glsl.cpp) reads them too.
std::vector<GLuint> call_lists_names(GLsizei n, GLenum type, const GLvoid *lists);

// framebuffer.cpp (§4.2.3): glClear.
void clear(Context &ctx, GLbitfield mask);

}  // namespace ll::ref
