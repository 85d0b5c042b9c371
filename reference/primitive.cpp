// Primitive assembly (GL 2.1 §2.6.1), flat shading (§2.14.7), face
// determination and culling (§2.14.1, §3.5.1), polygon mode (§3.5.4).
//
// Triangles are formed in the order Mesa's draw module forms them, keeping
// the provoking vertex (the one whose colour GL_FLAT uses) last:
//   strips: triangle i is (i, i+1, i+2), or (i+1, i, i+2) for odd i;
//   fans: (0, i+1, i+2); quads (a,b,c,d): (a,b,c), (a,c,d) with d's flat
//   colour, or (a,b,d), (b,c,d) where llvmpipe clips (see GL_QUADS below);
//   quad strips (a,b,d), (c,a,d) for the quad (a,b,d,c), in either order;
//   polygons: like fans, but flat colour from vertex 0 (§2.14.7).
#include "float_ops.h"
#include "pipeline.h"
#include "quirks.h"

#include "commands.h"

#include <algorithm>
#include <cstddef>
#include <string>

namespace ll::ref {

namespace {

// §3.5.5 as Mesa's draw module applies polygon offset to a triangle
// (draw_pipe_offset.c), after clipping and before the triangle becomes lines
// or points: to each vertex's window z, saturated to [0, 1], the offset
// o = units·r + m·factor, r = 2/(2^24 − 1), m = max(|a/det|, |b/det|) with
// (a, b) the x and y of the cross product of the edges v0 − v2 and v1 − v2,
// and det the piece's own (measured: 40 random triangles' depths, each piece
// of a clipped one included). max and the saturation are Mesa's MAX2 and
// SATURATE (a NaN slope takes the other one).
//
// The stage offsets every triangle of a draw once any of the three enables
// is on: by the offset (`Real`), or, where the draw's first triangle says no,
// by units and factor 0 (`Zero`): z + (0 + m·0), which is z unless the
// triangle has no area, whose m is infinite or not a number and whose z then
// becomes NaN (a depth of 0: measured, lightlab-fuzz seeds 476 and 796).
enum class StageOffset { None, Zero, Real };

void offset_vertices(const Context &ctx, WindowVertex w[3], StageOffset how) {
    if (how == StageOffset::None) return;
    const float ex = w[0].x - w[2].x, ey = w[0].y - w[2].y, ez = w[0].z - w[2].z;
    const float fx = w[1].x - w[2].x, fy = w[1].y - w[2].y, fz = w[1].z - w[2].z;
    const float a = ey * fz - ez * fy, b = ez * fx - ex * fz;
    const float inv_det = 1.0f / (ex * fy - ey * fx);
    const float dzdx = std::fabs(a * inv_det), dzdy = std::fabs(b * inv_det);
    const bool real = how == StageOffset::Real;
    const float units = real ? polygon_offset_units(ctx) : 0.0f;
    const float zoffset = units + (dzdx > dzdy ? dzdx : dzdy) * (real ? ctx.polygon.offset_factor : 0.0f);
    for (int i = 0; i < 3; i++) {
        const float z = w[i].z + zoffset;
        w[i].z = z > 1.0f ? 1.0f : (z < 0.0f ? 0.0f : z);
    }
}

// A filled triangle: inside the view volume it goes straight to the
// rasterizer; otherwise it is clipped (§2.12) and the pieces are drawn as
// triangles (v[i−1], v[i], v[0]), as Mesa's clipper emits them. Each piece
// decides its facing, culling and colours in raster_triangle. `draw_offset`:
// how the draw module offsets each piece first (see draw_triangle).
void fill(Context &ctx, const ProcessedVertex &a, const ProcessedVertex &b, const ProcessedVertex &c, bool flat,
          StageOffset draw_offset = StageOffset::None) {
    std::vector<WindowVertex> wv;
    if (point_inside(a) && point_inside(b) && point_inside(c)) {
        wv = {to_window(ctx, a), to_window(ctx, b), to_window(ctx, c)};
        offset_vertices(ctx, wv.data(), draw_offset);
        raster_triangle(ctx, wv[0], wv[1], wv[2], flat);
        return;
    }
    const std::vector<ProcessedVertex> poly = clip_polygon({a, b, c});
    for (const auto &p : poly) wv.push_back(to_window(ctx, p));
    for (std::size_t i = 2; i < wv.size(); i++) {
        WindowVertex t[3] = {wv[i - 1], wv[i], wv[0]};
        offset_vertices(ctx, t, draw_offset);
        raster_triangle(ctx, t[0], t[1], t[2], flat);
    }
}

// Edge flags (§2.6.2, §3.5.4): bit i set when the edge from vertex i to
// vertex i+1 is an edge of the primitive GL was given, not one made by
// cutting a quad or polygon into triangles; glPolygonMode's GL_LINE draws
// only those, GL_POINT only the vertices that begin one.
constexpr unsigned kAllEdges = 7;

// glPolygonMode needs the facing before the triangle becomes lines or
// points. Mesa's draw module decides it from the float window
// coordinates: det = (x0−x2)(y1−y2) − (y0−y2)(x1−x2), det < 0
// counter-clockwise (our y runs down), and det = 0 (no area: the poles
// of glutSolidSphere, a cone's apex) clockwise for the polygon mode:
// such a triangle's edges are drawn too.
float unfilled_det(const Context &ctx, const ProcessedVertex v[3]) {
    WindowVertex w[3];
    for (int i = 0; i < 3; i++) w[i] = to_window(ctx, v[i]);
    const float ex = w[0].x - w[2].x, ey = w[0].y - w[2].y, fx = w[1].x - w[2].x, fy = w[1].y - w[2].y;
    return ex * fy - ey * fx;
}

// The polygon mode of the face drawn. With culling on, Mesa gives the
// culled face the drawn face's polygon mode (only a triangle of no area can
// then still use it).
GLenum face_polygon_mode(const Context &ctx, bool front) {
    GLenum front_mode = ctx.polygon.mode[0], back_mode = ctx.polygon.mode[1];
    if (ctx.polygon.cull_face && ctx.polygon.cull_face_mode == GL_FRONT) front_mode = back_mode;
    if (ctx.polygon.cull_face && ctx.polygon.cull_face_mode == GL_BACK) back_mode = front_mode;
    return front ? front_mode : back_mode;
}

// Mesa's draw module offsets the triangles of a draw with an unfilled
// face by the enable of the first triangle's mode (GL_POLYGON_OFFSET_FILL,
// _LINE or _POINT), and every later triangle of the draw as that one,
// whatever its own mode (draw_pipe_offset.c offset_first_tri); llvmpipe
// then offsets the filled ones again, per fragment, by
// GL_POLYGON_OFFSET_FILL (raster_triangle).
// (Quirk polygon-offset-first-triangle; GL 2.1 offsets each by its own.)
StageOffset unfilled_stage_offset(Context &ctx, GLenum mode) {
    const bool own = mode == GL_FILL   ? ctx.polygon.offset_fill
                     : mode == GL_LINE ? ctx.polygon.offset_line
                                       : ctx.polygon.offset_point;
    if (ctx.draw_offset == Context::DrawOffset::Undecided)
        ctx.draw_offset = own ? Context::DrawOffset::On : Context::DrawOffset::Off;
    bool offset = own;
    if (quirk(QuirkId::OffsetFirstTriangle)) {
        offset = ctx.draw_offset == Context::DrawOffset::On;
        if (offset != own && (ctx.polygon.offset_factor != 0.0f || ctx.polygon.offset_units != 0.0f))
            quirk_applied(QuirkId::OffsetFirstTriangle);
    }
    return !any_polygon_offset(ctx) ? StageOffset::None : offset ? StageOffset::Real : StageOffset::Zero;
}

// §3.5.4, a triangle drawn as GL_LINE or GL_POINT. As llvmpipe's draw
// module: the triangle is clipped first, the edge flags carried along
// (clip_polygon), and the pieces, a fan (v[i−1], v[i], v[0]) as for filled
// triangles, become their flagged edges or the vertices that begin one.
// Unclipped, that is the triangle itself.
void draw_unfilled(Context &ctx, const ProcessedVertex v[3], unsigned edges, GLenum mode, StageOffset stage,
                   bool is_flat, int face) {
    std::vector<bool> flags = {(edges & 1u) != 0, (edges & 2u) != 0, (edges & 4u) != 0};
    const std::vector<ProcessedVertex> poly = clip_polygon({v[0], v[1], v[2]}, &flags);
    const size_t n = poly.size();
    auto emit = [&](const ProcessedVertex *t[3], const bool f[3]) {
        WindowVertex tw[3];
        for (int i = 0; i < 3; i++) tw[i] = to_window(ctx, *t[i]);
        offset_vertices(ctx, tw, stage);
        // Mesa's unfilled stage (draw_pipe_unfilled.c): the edges in the
        // order 2→0, 0→1, 1→2; the points in the order 0, 1, 2.
        for (int k = 0; k < 3; k++) {
            const int e = mode == GL_LINE ? (k + 2) % 3 : k;
            if (!f[e]) continue;
            if (mode == GL_LINE)
                raster_line(ctx, tw[e], tw[(e + 1) % 3], is_flat, face);
            else
                raster_point(ctx, tw[e], face);
        }
    };
    if (n == 3 && !poly[0].from_clipping && !poly[1].from_clipping && !poly[2].from_clipping &&
        point_inside(poly[0]) && point_inside(poly[1]) && point_inside(poly[2])) {
        const ProcessedVertex *t[3] = {&poly[0], &poly[1], &poly[2]};
        const bool f[3] = {flags[0], flags[1], flags[2]};
        return emit(t, f);
    }
    for (size_t i = 2; i < n; i++) {
        const ProcessedVertex *t[3] = {&poly[i - 1], &poly[i], &poly[0]};
        const bool f[3] = {flags[i - 1], i == n - 1 && flags[n - 1], i == 2 && flags[0]};
        emit(t, f);
    }
}

void draw_triangle(Context &ctx, const ProcessedVertex &a, const ProcessedVertex &b,
                   const ProcessedVertex &c, const ProcessedVertex &provoking, unsigned edges = kAllEdges) {
    const bool is_flat = ctx.lighting.shade_model == GL_FLAT;
    const bool filled = ctx.polygon.mode[0] == GL_FILL && ctx.polygon.mode[1] == GL_FILL;
    if (filled && !is_flat) return fill(ctx, a, b, c, false);  // the common case, without copies
    ProcessedVertex v[3] = {a, b, c};
    if (is_flat) {
        // §2.14.7: every vertex takes the provoking vertex's colours.
        for (auto &p : v) {
            p.front = provoking.front;
            p.back = provoking.back;
            p.front_secondary = provoking.front_secondary;
            p.back_secondary = provoking.back_secondary;
        }
    }
    if (filled) return fill(ctx, v[0], v[1], v[2], is_flat);

    const float det = unfilled_det(ctx, v);
    const bool front = (ctx.polygon.front_face == GL_CCW) == (det < 0);
    // Culling takes a triangle of no area for a back face whichever winding
    // is front (measured on llvmpipe: culled by GL_BACK, kept by GL_FRONT).
    const bool cull_front = det == 0.0f ? false : front;
    if (ctx.polygon.cull_face && (ctx.polygon.cull_face_mode == GL_FRONT_AND_BACK || (ctx.polygon.cull_face_mode == GL_FRONT) == cull_front))
        return;
    const GLenum mode = face_polygon_mode(ctx, front);
    const StageOffset stage = unfilled_stage_offset(ctx, mode);
    if (mode == GL_FILL) return fill(ctx, v[0], v[1], v[2], is_flat, stage);
    // The colours: Mesa's two-sided stage takes the back ones only where
    // det has the back face's sign, so a triangle of no area keeps its
    // front colours though its polygon mode is the back face's.
    const int face = (front || det == 0.0f || !ctx.lighting.light_model_two_side || !ctx.lighting.enabled) ? 0 : 1;
    draw_unfilled(ctx, v, edges, mode, stage, is_flat, face);
}

void draw_line(Context &ctx, ProcessedVertex a, ProcessedVertex b) {
    // §2.14.7: a segment's flat colour is its second vertex's.
    if (ctx.lighting.shade_model == GL_FLAT) {
        a.front = b.front;
        a.front_secondary = b.front_secondary;
    }
    if (!clip_line(a, b)) return;
    raster_line(ctx, to_window(ctx, a), to_window(ctx, b), ctx.lighting.shade_model == GL_FLAT, 0);
}

void draw_point(Context &ctx, const ProcessedVertex &p) {
    if (!point_inside(p)) return;
    raster_point(ctx, to_window(ctx, p), 0);
}

// glPolygonMode other than GL_FILL for either face: llvmpipe then sends the
// whole draw through its draw module's pipeline (the unfilled stage), so
// its quads are split as clipped ones are.
bool unfilled(const Context &ctx) { return ctx.polygon.mode[0] != GL_FILL || ctx.polygon.mode[1] != GL_FILL; }

// Mesa's draw module runs a draw in segments of at most this many
// vertices, and decides for each whether it needs clipping (measured: a
// GL_QUADS draw of 1025 quads, the last one clipped, splits the first 1024
// as unclipped ones).
constexpr int kDrawSegment = 4096;

// Whether any of the vertices [first, end) is outside the view volume.
bool segment_needs_clipping(const std::vector<ProcessedVertex> &v, int first, int end) {
    for (int i = first; i < end; i++)
        if (!point_inside(v[i])) return true;
    return false;
}

// How a quad becomes two triangles is the implementation's choice
// (§2.6.1). llvmpipe's is (a,b,c), (a,c,d) when its draw module
// hands the vertices straight to setup, and (a,b,d), (b,c,d) when
// they go through its clipping pipeline: under GL_FLAT (unless the
// colour is a constant: see unlit_constant_color), and for
// every quad of a segment (kDrawSegment vertices of one draw) in
// which any vertex is outside the view volume (measured with
// lightlab-fuzz; see tests/conformance/quad-split.c), and in every
// draw with a polygon mode other than GL_FILL.
void assemble_quads(Context &ctx, const std::vector<ProcessedVertex> &v) {
    const int n = static_cast<int>(v.size());
    for (int first = 0; first + 3 < n; first += kDrawSegment) {
        const int end = std::min(n - n % 4, first + kDrawSegment);
        const bool flat = ctx.lighting.shade_model == GL_FLAT && !ctx.draw_color_constant;
        // Under --shading phong (lightlab's GLSL program bound) llvmpipe
        // 25.0 splits every quad the pipeline's way (measured: a lit quad
        // of four colours, and lightlab-fuzz --shading phong; Mesa 22.3
        // splits as with fixed function; releases between unmeasured).
        const bool glsl_quads = ctx.config.phong && ctx.lighting.enabled && llvmpipe_at_least({25, 0});
        const bool pipeline =
            flat || unfilled(ctx) || segment_needs_clipping(v, first, end) || ctx.list_nesting > 0 || glsl_quads;
        for (int i = first; i + 3 < end; i += 4) {
            // The diagonal is no edge of the quad (edge flags 0b101 and
            // 0b011, or 0b011 and 0b110).
            if (pipeline) {
                draw_triangle(ctx, v[i], v[i + 1], v[i + 3], v[i + 3], 0b101);
                draw_triangle(ctx, v[i + 1], v[i + 2], v[i + 3], v[i + 3], 0b011);
            } else {
                draw_triangle(ctx, v[i], v[i + 1], v[i + 2], v[i + 3], 0b011);
                draw_triangle(ctx, v[i], v[i + 2], v[i + 3], v[i + 3], 0b110);
            }
        }
    }
}

// Quad i is (2i, 2i+1, 2i+3, 2i+2) in GL's order; its flat colour is
// 2i+3's. llvmpipe draws the triangles (2i, 2i+1, 2i+3) and
// (2i+2, 2i, 2i+3), in this order, or in the other one when any
// vertex of the strip is outside the view volume (measured: which
// comes first shows where a folded quad overlaps itself; another
// order of the vertices changes pixels by 1 LSB where setup rounds).
void assemble_quad_strip(Context &ctx, const std::vector<ProcessedVertex> &v) {
    const int n = static_cast<int>(v.size());
    const bool pipeline = unfilled(ctx) || segment_needs_clipping(v, 0, n - n % 2);
    for (int i = 0; i + 3 < n; i += 2) {
        if (!pipeline) draw_triangle(ctx, v[i], v[i + 1], v[i + 3], v[i + 3], 0b011);
        draw_triangle(ctx, v[i + 2], v[i], v[i + 3], v[i + 3], 0b101);
        if (pipeline) draw_triangle(ctx, v[i], v[i + 1], v[i + 3], v[i + 3], 0b011);
    }
}

}  // namespace

void assemble(Context &ctx, GLenum mode, const std::vector<ProcessedVertex> &v) {
    flush_bitmap_cache(ctx);
    validate_fragment_state(ctx);
    const UserClipPlanes planes(derive(ctx).user_planes);
    const FlushDenormals ftz;  // clipping and setup, as draw and lp_setup run them
    const int n = static_cast<int>(v.size());
    switch (mode) {
    case GL_POINTS:
        for (int i = 0; i < n; i++) draw_point(ctx, v[i]);
        break;
    case GL_LINES:
        for (int i = 0; i + 1 < n; i += 2) draw_line(ctx, v[i], v[i + 1]);
        break;
    case GL_LINE_STRIP:
        for (int i = 0; i + 1 < n; i++) draw_line(ctx, v[i], v[i + 1]);
        break;
    case GL_LINE_LOOP:
        for (int i = 0; i + 1 < n; i++) draw_line(ctx, v[i], v[i + 1]);
        if (n >= 2) draw_line(ctx, v[n - 1], v[0]);
        break;
    case GL_TRIANGLES:
        for (int i = 0; i + 2 < n; i += 3) draw_triangle(ctx, v[i], v[i + 1], v[i + 2], v[i + 2]);
        break;
    case GL_TRIANGLE_STRIP:
        for (int i = 0; i + 2 < n; i++) {
            if (i & 1)
                draw_triangle(ctx, v[i + 1], v[i], v[i + 2], v[i + 2]);
            else
                draw_triangle(ctx, v[i], v[i + 1], v[i + 2], v[i + 2]);
        }
        break;
    case GL_TRIANGLE_FAN:
        for (int i = 0; i + 2 < n; i++) draw_triangle(ctx, v[0], v[i + 1], v[i + 2], v[i + 2]);
        break;
    case GL_QUADS:
        assemble_quads(ctx, v);
        break;
    case GL_QUAD_STRIP:
        assemble_quad_strip(ctx, v);
        break;
    case GL_POLYGON:
        // Triangle (i+1, i+2, 0): its first edge is the polygon's; the
        // other two only for the last and the first triangle.
        for (int i = 0; i + 2 < n; i++)
            draw_triangle(ctx, v[i + 1], v[i + 2], v[0], v[0],
                          1u | (i + 3 == n ? 2u : 0u) | (i == 0 ? 4u : 0u));
        break;
    default:
        break;  // rejected with GL_INVALID_ENUM before assembly
    }
}

}  // namespace ll::ref
