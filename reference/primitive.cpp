// Primitive assembly (GL 2.1 §2.6.1), flat shading (§2.14.7), face
// determination and culling (§2.14.1, §3.5.1), polygon mode (§3.5.4).
//
// Triangles are formed in the order Mesa's draw module forms them, keeping
// the provoking vertex (the one whose colour GL_FLAT uses) last:
//   strips: triangle i is (i, i+1, i+2), or (i+1, i, i+2) for odd i;
//   fans: (0, i+1, i+2); quads (a,b,c,d): (a,b,c), (a,c,d) with d's flat colour
//   (measured: the other diagonal changed 71% of alpha-blend's pixels);
//   polygons: like fans, but flat colour from vertex 0 (§2.14.7).
#include "pipeline.h"

#include <cstddef>

namespace ll::ref {

namespace {

void draw_triangle(Context &ctx, const ProcessedVertex &a, const ProcessedVertex &b,
                   const ProcessedVertex &c, const ProcessedVertex &provoking) {
    const bool is_flat = ctx.shade_model == GL_FLAT;
    const bool filled_fast = ctx.polygon_mode[0] == GL_FILL && ctx.polygon_mode[1] == GL_FILL && !is_flat &&
                             point_inside(a) && point_inside(b) && point_inside(c);
    if (filled_fast) {  // the common case, without copies
        raster_triangle(ctx, to_window(ctx, a), to_window(ctx, b), to_window(ctx, c), false);
        return;
    }
    std::vector<ProcessedVertex> poly = {a, b, c};
    if (is_flat) {
        // §2.14.7: every vertex takes the provoking vertex's colours.
        for (auto &p : poly) {
            p.front = provoking.front;
            p.back = provoking.back;
            p.front_secondary = provoking.front_secondary;
            p.back_secondary = provoking.back_secondary;
        }
    }
    const bool filled = ctx.polygon_mode[0] == GL_FILL && ctx.polygon_mode[1] == GL_FILL;
    int face = 0;
    if (!filled) {
        // glPolygonMode needs the facing before the triangle becomes lines or
        // points. Mesa's draw module decides it from the float window
        // coordinates: det = (x0−x2)(y1−y2) − (y0−y2)(x1−x2), zero area culled,
        // det < 0 counter-clockwise (our y runs down).
        WindowVertex w[3];
        for (int i = 0; i < 3; i++) w[i] = to_window(ctx, poly[i]);
        const float ex = w[0].x - w[2].x, ey = w[0].y - w[2].y, fx = w[1].x - w[2].x, fy = w[1].y - w[2].y;
        const float det = ex * fy - ey * fx;
        if (det == 0.0f) return;
        const bool front = (ctx.front_face == GL_CCW) == (det < 0);
        if (ctx.cull_face && (ctx.cull_face_mode == GL_FRONT_AND_BACK || (ctx.cull_face_mode == GL_FRONT) == front))
            return;
        face = (front || !ctx.light_model_two_side || !ctx.lighting) ? 0 : 1;
        if (ctx.polygon_mode[front ? 0 : 1] == GL_FILL) {
            poly = clip_polygon(poly);
            for (std::size_t i = 2; i < poly.size(); i++)
                raster_triangle(ctx, to_window(ctx, poly[i - 1]), to_window(ctx, poly[i]), to_window(ctx, poly[0]), is_flat);
            return;
        }
        const GLenum mode = ctx.polygon_mode[front ? 0 : 1];
        poly = clip_polygon(poly);
        std::vector<WindowVertex> wv;
        for (auto &p : poly) wv.push_back(to_window(ctx, p));
        if (mode == GL_LINE) {
            for (std::size_t i = 0; i < wv.size(); i++) raster_line(ctx, wv[i], wv[(i + 1) % wv.size()], is_flat, face);
        } else {
            for (auto &p : wv) raster_point(ctx, p, face);
        }
        return;
    }
    // Inside the view volume: no clipping to do.
    if (point_inside(poly[0]) && point_inside(poly[1]) && point_inside(poly[2])) {
        raster_triangle(ctx, to_window(ctx, poly[0]), to_window(ctx, poly[1]), to_window(ctx, poly[2]), is_flat);
        return;
    }
    // §2.12: clip as a polygon; the pieces are drawn as triangles
    // (v[i−1], v[i], v[0]), as Mesa's clipper emits them, each deciding its
    // facing and colours in raster_triangle.
    poly = clip_polygon(poly);
    if (poly.size() < 3) return;
    std::vector<WindowVertex> wv;
    for (auto &p : poly) wv.push_back(to_window(ctx, p));
    for (std::size_t i = 2; i < wv.size(); i++) raster_triangle(ctx, wv[i - 1], wv[i], wv[0], is_flat);
}

void draw_line(Context &ctx, ProcessedVertex a, ProcessedVertex b) {
    // §2.14.7: a segment's flat colour is its second vertex's.
    if (ctx.shade_model == GL_FLAT) {
        a.front = b.front;
        a.front_secondary = b.front_secondary;
    }
    if (!clip_line(a, b)) return;
    raster_line(ctx, to_window(ctx, a), to_window(ctx, b), ctx.shade_model == GL_FLAT, 0);
}

void draw_point(Context &ctx, const ProcessedVertex &p) {
    if (!point_inside(p)) return;
    raster_point(ctx, to_window(ctx, p), 0);
}

}  // namespace

void assemble(Context &ctx, GLenum mode, const std::vector<ProcessedVertex> &v) {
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
        for (int i = 0; i + 3 < n; i += 4) {
            draw_triangle(ctx, v[i], v[i + 1], v[i + 2], v[i + 3]);
            draw_triangle(ctx, v[i], v[i + 2], v[i + 3], v[i + 3]);
        }
        break;
    case GL_QUAD_STRIP:
        // Quad i is (2i, 2i+1, 2i+3, 2i+2) in GL's order; its flat colour is 2i+3's.
        for (int i = 0; i + 3 < n; i += 2) {
            draw_triangle(ctx, v[i], v[i + 1], v[i + 3], v[i + 3]);
            draw_triangle(ctx, v[i], v[i + 3], v[i + 2], v[i + 3]);
        }
        break;
    case GL_POLYGON:
        for (int i = 0; i + 2 < n; i++) draw_triangle(ctx, v[i + 1], v[i + 2], v[0], v[0]);
        break;
    default:
        break;  // rejected with GL_INVALID_ENUM before assembly
    }
}

}  // namespace ll::ref
