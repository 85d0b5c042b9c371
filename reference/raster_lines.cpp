// Rasterization of points and line segments (GL 2.1 §3.3, §3.4), with
// llvmpipe's conventions (Mesa 22.3: lp_setup_point.c, lp_setup_line.c):
// lines as one-pixel-wide parallelograms whose ends follow the diamond-exit
// rule, points at the pixel holding the snapped point. Window coordinates,
// the edge rule and the colour planes are the triangles' (raster.h,
// raster.cpp).
#include "raster.h"

#include "explain.h"
#include "quirks.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace ll::ref::LL_RASTER_NS {

namespace {

// util_iround, which snaps lines and points (and their sizes) to 1/256
// pixel in llvmpipe's subpixel_snap (lp_setup_point.c, lp_setup_line.c).
// Up to Mesa 23.0 it was (int)(f ± 0.5f): halves away from zero, saturated
// to int's range. From 23.1 (src/util/u_math.h, "util: Implement util_iround
// with lrintf unconditionally") it is (int)lrintf(f): halves to even, and a
// value past int's range wraps as the conversion from long does. Triangles
// are not snapped through it (lp_setup_tri.c rounds to even in every
// release). Callers reject non-finite coordinates first.
int iround(float f) {
    if (llvmpipe_at_least({23, 1})) {
        const float r = std::nearbyint(f);  // the default rounding mode: halves to even
        if (!(std::fabs(r) < 9.2e18f)) return 0;  // lrintf's LONG_MIN, whose low 32 bits are 0
        return static_cast<int>(static_cast<unsigned>(static_cast<long long>(r)));
    }
    const float r = f >= 0.0f ? f + 0.5f : f - 0.5f;
    if (!(r > -2147483648.0f)) return INT_MIN;
    if (r >= 2147483648.0f) return INT_MAX;
    return static_cast<int>(r);
}

// frac(f) = f − ⌊f⌋; "positive" is v ≥ 0.
float frac(float f) { return f - std::floor(f); }
bool positive(float v) { return v >= 0.0f; }

// §3.4.1's diamond-exit rule, decided as llvmpipe decides it: does the
// segment produce a fragment at its first end point (draws_start) and at
// its last (draws_end)? xoff/yoff are the end point's offsets from its
// pixel centre, dx/dy the segment's first-minus-last deltas, frac_minor the
// end point's fractional minor-axis coordinate, slope d(minor)/d(major).
// llvmpipe's one asymmetry: a y-major line's end counts an intersection at
// exactly 0.
bool draws_start(float xoff, float yoff, float dx, float dy, float frac_minor, float slope, bool x_major) {
    if (std::fabs(xoff) + std::fabs(yoff) < 0.5f) return true;  // starts inside the diamond
    if (x_major) {
        if (positive(xoff) == positive(-dx)) return false;  // behind the start
        if (positive(-yoff) != positive(dy)) return true;
    } else {
        if (positive(-yoff) == positive(dy)) return false;
        if (positive(xoff) != positive(-dx)) return true;
    }
    const float hit = frac_minor + (x_major ? xoff : yoff) * slope;  // where it crosses the centre line
    return hit < 1.0f && hit > 0.0f;
}

bool draws_end(float xoff, float yoff, float dx, float dy, float frac_minor, float slope, bool x_major) {
    if (std::fabs(xoff) + std::fabs(yoff) < 0.5f) return false;  // ends inside the diamond
    if (x_major) {
        if (positive(xoff) != positive(-dx)) return false;
        if (positive(-yoff) == positive(dy)) return true;
    } else {
        if (positive(-yoff) != positive(dy)) return false;
        if (positive(xoff) == positive(-dx)) return true;
    }
    const float hit = frac_minor + (x_major ? xoff : yoff) * slope;
    return x_major ? (hit < 1.0f && hit > 0.0f) : (hit < 1.0f && hit >= 0.0f);
}

// A segment's end points, as x_major_quad and y_major_quad need them.
struct LineEnds {
    const WindowVertex &a, &b;
    float dx, dy;              // first minus last
    float xd1, yd1, xd2, yd2;  // each end's offset from its pixel centre
    long long half_width;      // half the line width across the minor axis, in 1/256
    bool lines_23_2;           // llvmpipe_at_least({23, 2}): see raster_line
};

// The parallelogram llvmpipe rasterizes for a segment: its corners in 1/256
// pixel, 0→1→2→3, and the direction of the attribute gradient.
struct LineQuad {
    long long X[4], Y[4];
    float coef_dx, coef_dy;
};

// The quad's corners in 1/256 pixel: the two ends, first v1 then v2, moved
// by their offsets, and half the width either side across the minor axis.
void set_corners(LineQuad &q, const WindowVertex &v1, const WindowVertex &v2, float off1x, float off1y, float off2x,
                 float off2y, long long half_width, bool x_major) {
    const long long x1 = iround((v1.x + off1x - 0.5f) * 256.0f), x2 = iround((v2.x + off2x - 0.5f) * 256.0f);
    const long long y1 = iround((v1.y + off1y - 0.5f) * 256.0f), y2 = iround((v2.y + off2y - 0.5f) * 256.0f);
    const long long w = x_major ? 0 : half_width, h = x_major ? half_width : 0;
    const long long xs[4] = {x1 - w, x2 - w, x2 + w, x1 + w}, ys[4] = {y1 - h, y2 - h, y2 + h, y1 + h};
    std::copy(xs, xs + 4, q.X);
    std::copy(ys, ys + 4, q.Y);
}

// An x-major segment: its ends moved along x, drawn from left to right.
LineQuad x_major_quad(const LineEnds &l) {
    const WindowVertex &a = l.a, &b = l.b;
    const float dx = l.dx, dy = l.dy, xd1 = l.xd1, yd1 = l.yd1;
    float xd2 = l.xd2, yd2 = l.yd2;
    const long long kHalfWidth = l.half_width;
    const bool lines_23_2 = l.lines_23_2;
    const WindowVertex *v1 = &a, *v2 = &b;
    float off1x = 0, off1y = 0, off2x = 0, off2y = 0;  // shifts of the first and last end
    LineQuad q;
    const float slope = dy / dx;
    if (yd2 == -0.5f && dy < 0) yd2 = 0.5f;
    const bool start = draws_start(xd1, yd1, dx, dy, frac(a.y), slope, true);
    const bool end = draws_end(xd2, yd2, dx, dy, frac(b.y), slope, true);
    const bool would_start = positive(-xd1) != positive(dx);
    const bool would_end = lines_23_2 ? (dx < 0 ? xd2 > 0 : xd2 <= 0) : (positive(xd2) == positive(-dx) || xd2 == 0);
    q.coef_dx = dx * (1 + slope * slope);
    q.coef_dy = 0;
    if (dx < 0) {  // draw from left to right: the last end is now first
        std::swap(v1, v2);
        if (would_start != start) off2x = -xd1 - 0.5f, off2y = off2x * slope;
        if (would_end != end) off1x = -xd2 - 0.5f, off1y = off1x * slope;
    } else {
        if (would_start != start) off1x = -xd1 + 0.5f, off1y = off1x * slope;
        if (would_end != end) off2x = -xd2 + 0.5f, off2y = off2x * slope;
    }
    set_corners(q, *v1, *v2, off1x, off1y, off2x, off2y, kHalfWidth, true);
    return q;
}

// A y-major segment: its ends moved along y, drawn from the top down.
LineQuad y_major_quad(const LineEnds &l) {
    const WindowVertex &a = l.a, &b = l.b;
    const float dx = l.dx, dy = l.dy, xd1 = l.xd1, yd1 = l.yd1;
    float xd2 = l.xd2, yd2 = l.yd2;
    const long long kHalfWidth = l.half_width;
    const bool lines_23_2 = l.lines_23_2;
    const WindowVertex *v1 = &a, *v2 = &b;
    float off1x = 0, off1y = 0, off2x = 0, off2y = 0;  // shifts of the first and last end
    LineQuad q;
    const float slope = dx / dy;
    if (xd2 == -0.5f && dx < 0) xd2 = 0.5f;
    const bool start = draws_start(xd1, yd1, dx, dy, frac(a.x), slope, false);
    const bool end = draws_end(xd2, yd2, dx, dy, frac(b.x), slope, false);
    const bool would_start = positive(yd1) == positive(dy);
    const bool would_end = lines_23_2 ? (dy > 0 ? yd2 < 0 : yd2 >= 0) : (positive(-yd2) == positive(dy) || yd2 == 0);
    q.coef_dx = 0;
    q.coef_dy = dy * (1 + slope * slope);
    if (dy > 0) {  // draw from the top down: the last end is now first
        std::swap(v1, v2);
        if (would_start != start) off2y = -yd1 + 0.5f, off2x = off2y * slope;
        if (would_end != end) off1y = -yd2 + 0.5f, off1x = off1y * slope;
    } else {
        if (would_start != start) off1y = -yd1 - 0.5f, off1x = off1y * slope;
        if (would_end != end) off2y = -yd2 - 0.5f, off2x = off2y * slope;
    }
    set_corners(q, *v1, *v2, off1x, off1y, off2x, off2y, kHalfWidth, false);
    return q;
}

}  // namespace

void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, int face) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
        return;  // as a NaN triangle: nothing
    // §3.4.1. llvmpipe (lp_setup_line.c) draws a segment as a
    // parallelogram the line width wide across its minor axis, rasterized with
    // the triangles' edge rule, and moves its two ends along the line by
    // the amount that makes it start and stop where GL's diamond-exit rule
    // does. These are the same decisions, in the same float arithmetic.
    const float dx = a.x - b.x, dy = a.y - b.y;  // first minus last
    const float len2 = dx * dx + dy * dy;
    if (len2 == 0.0f) return;
    const float one_over_len2 = 1.0f / len2;
    const float xd1 = a.x - std::floor(a.x) - 0.5f, yd1 = a.y - std::floor(a.y) - 0.5f;
    const float xd2 = b.x - std::floor(b.x) - 0.5f, yd2 = b.y - std::floor(b.y) - 0.5f;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    // Half the line width across the minor axis, in 1/256. The width, at
    // least 1, is rounded to an integer by util_iround (try_setup_line):
    // halves up until Mesa 23.0 (2.5 is 3), to even from 23.1 (2.5 is 2,
    // 3.5 is 4); then halved: 128 for width 1.
    const long long width = std::min(255, iround(std::max(1.0f, ctx.line.width)));  // at most llvmpipe's 255
    const long long kHalfWidth = width * 256 / 2;
    // Whether llvmpipe already counts an end as drawn by the diamond rule
    // (try_setup_line's will_draw_start and will_draw_end). Mesa 23.2
    // ("llvmpipe: fix some corner cases with line rendering") changed one
    // case of each axis: a last end exactly at a pixel centre's x (x-major,
    // drawn right to left) or y (y-major, drawn downwards in GL's y-up
    // terms) no longer counts, for window-system buffers (bottom_edge_rule).
    const bool lines_23_2 = llvmpipe_at_least({23, 2});
    const LineEnds line_ends{a, b, dx, dy, xd1, yd1, xd2, yd2, kHalfWidth, lines_23_2};
    const LineQuad q = x_major ? x_major_quad(line_ends) : y_major_quad(line_ends);
    const long long *X = q.X, *Y = q.Y;
    // Four edges, 0→1→2→3→0, with the triangles' rule and bias.
    Edge e[4];
    for (int i = 0; i < 4; i++) e[i] = make_edge(X[i], Y[i], X[(i + 1) % 4], Y[(i + 1) % 4]);
    const int bx0 = std::max<long long>(0, (std::min({X[0], X[1], X[2], X[3]}) + 255) >> 8);
    const int bx1 = std::min<long long>(ctx.width - 1, ((std::max({X[0], X[1], X[2], X[3]}) + 255) >> 8) - 1);
    const int by0 = std::max<long long>(0, (std::min({Y[0], Y[1], Y[2], Y[3]}) + 256) >> 8);
    const int by1 = std::min<long long>(ctx.height - 1, ((std::max({Y[0], Y[1], Y[2], Y[3]}) + 256) >> 8) - 1);

    // Attributes vary along the major axis only: dadx = (a1 − a2)·coef_dx/len²,
    // from the unswapped end points, the first of which anchors a0.
    auto plane = [&](float a1, float a2) {
        Plane p;
        const float da = a1 - a2;
        p.dadx = da * q.coef_dx * one_over_len2;
        p.dady = da * q.coef_dy * one_over_len2;
        p.a0 = a1 - (p.dadx * (a.x - 0.5f) + p.dady * (a.y - 0.5f));
        return p;
    };
    const Plane z_plane = plane(a.z, b.z);
    // GL_FLAT: the segment's second vertex's colour (§2.14.7).
    const ColorPlanes colors = color_planes(ctx, flat, !(a.inv_w == 1.0f && b.inv_w == 1.0f), face, b,
                                            [&](auto value) { return plane(value(a), value(b)); });

    for (int py = by0; py <= by1; py++) {
        for (int px = bx0; px <= bx1; px++) {
            bool inside = true;
            for (int i = 0; i < 4 && inside; i++)
                inside = e[i].c + e[i].dcdy * 256 * py - e[i].dcdx * 256 * px > 0;
            if (!inside) continue;
            const float fx = static_cast<float>(px), fy = static_cast<float>(py);
            const Vec4 col = colors.at(fx, fy);
            if (explained_pixel(ctx, px, py)) {
                const WindowVertex *ends[2] = {&a, &b};
                explain_primitive(ctx, "line", ends, 2, face, colors.flat, 1, px, py);
            }
            fragment(ctx, px, py, depth24(z_plane.at(fx, fy)), col);
        }
    }
}

void raster_point(Context &ctx, const WindowVertex &p, int face) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;  // as a NaN triangle: nothing
    // §3.3: a square of n x n pixels. llvmpipe (lp_setup_point.c) snaps the
    // size to 1/256 with util_iround and takes n = ⌊(s + 127) / 256⌋ of the
    // snapped s: the size rounded to the nearest integer, halves down (2.5
    // is 2). After it snaps the point to 1/256 the same way, its first
    // column is ⌊x − n/2 + 1/2⌋ and its first row (y down) one less than the
    // rounded y − n/2 + 1/2, taken only once that is positive; for n = 1,
    // the pixel containing the point. Pixels outside the framebuffer are
    // left out. (util_iround's halves moved to even in Mesa 23.1: see iround.)
    const float size = ctx.point.size;
    const long long n = std::min<long long>(
        255, std::max<long long>(1, (static_cast<long long>(iround(256.0f * std::min(size, 1e6f))) + 127) >> 8));
    if (std::fabs(p.x) > 1e9f || std::fabs(p.y) > 1e9f) return;
    const long long X = iround(256.0f * p.x) - 128 * n + 128, Y1 = iround(256.0f * p.y) - 128 * n + 128;
    const long long x0 = floor_div(X, 256), y0 = floor_div(Y1 - 1, 256);
    // The colour is the vertex's, through llvmpipe's perspective divide
    // (none for a constant colour: see unlit_constant_color).
    Vec4 col = p.color[face];
    if (!ctx.draw_color_constant)
        for (int k = 0; k < 4; k++) col[k] = (p.color[face][k] * p.inv_w) * (1.0f / p.inv_w);
    if (uses_secondary(ctx)) col = color_sum(col, p.secondary[face], !ctx.fog.enabled);
    if (ctx.fog.enabled) col = fog_of(ctx).apply(col, (p.fog * p.inv_w) * (1.0f / p.inv_w));
    if (n == 1 && (X < 0 || Y1 < 1)) return;  // size 1: the pixel is off the framebuffer
    const uint32_t depth = depth24(p.z);
    for (long long py = std::max(0LL, y0); py < std::min<long long>(ctx.height, y0 + n); py++)
        for (long long px = std::max(0LL, x0); px < std::min<long long>(ctx.width, x0 + n); px++) {
            if (explained_pixel(ctx, px, py)) {
                const WindowVertex *one[1] = {&p};
                explain_primitive(ctx, "point", one, 1, face, true, 0, static_cast<int>(px), static_cast<int>(py));
            }
            fragment(ctx, static_cast<int>(px), static_cast<int>(py), depth, col);
        }
}

}  // namespace ll::ref::LL_RASTER_NS

#undef LL_RASTER_NS
#undef LL_FMA
