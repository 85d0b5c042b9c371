// Rasterization (GL 2.1 §2.11.1, §3.3-§3.5), with llvmpipe's conventions so
// that the reference covers the same pixels with the same values:
//  - window coordinates with y running down from the top row, as Mesa uses
//    them for window-system framebuffers (the viewport's y is flipped);
//  - vertices snapped to 1/256 pixel (round to nearest), samples at pixel
//    centres, a pixel on an edge belongs to the triangle whose edge is a
//    top or a left one;
//  - attributes from float plane equations a(x,y) = a0 + dadx·x + dady·y,
//    perspective-correct through 1/w;
//  - colour to 8 bits by round-to-nearest-even of 255·c, depth to 24 bits.
#include "pipeline.h"

#include <algorithm>
#include <cmath>

namespace ll::ref {

namespace {

constexpr int kSubpixelBits = 8;  // FIXED_ORDER in llvmpipe
constexpr int kOne = 1 << kSubpixelBits;

uint32_t depth24(float z) {
    const float clamped = std::clamp(z, 0.0f, 1.0f);
    return static_cast<uint32_t>(std::lrint(static_cast<double>(clamped) * 16777215.0));
}

// A plane a(x,y) = a0 + dadx·x + dady·y through three values at the three
// vertices, in pixel coordinates whose integers are pixel centres.
struct Plane {
    float a0, dadx, dady;
    float at(int x, int y) const { return a0 + dadx * static_cast<float>(x) + dady * static_cast<float>(y); }
};

Plane make_plane(const WindowVertex *v[3], const float a[3], float one_over_area) {
    const float dx01 = v[0]->x - v[1]->x, dy01 = v[0]->y - v[1]->y;
    const float dx20 = v[2]->x - v[0]->x, dy20 = v[2]->y - v[0]->y;
    const float da01 = a[0] - a[1], da20 = a[2] - a[0];
    Plane p;
    p.dadx = (da01 * dy20 - dy01 * da20) * one_over_area;
    p.dady = (da20 * dx01 - dx20 * da01) * one_over_area;
    // Pixel (x, y) is sampled at (x + 0.5, y + 0.5).
    p.a0 = a[0] - (p.dadx * (v[0]->x - 0.5f) + p.dady * (v[0]->y - 0.5f));
    return p;
}

}  // namespace

bool uses_secondary(const Context &ctx) {
    return ctx.lighting && ctx.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
}

// §3.9: the colour sum, primary + secondary, clamped to 1.
Vec4 color_sum(const Vec4 &primary, const Vec4 &secondary) {
    Vec4 c = primary;
    for (int k = 0; k < 3; k++) c[k] = std::min(primary[k] + secondary[k], 1.0f);
    return c;
}

WindowVertex to_window(const Context &ctx, const ProcessedVertex &v, const Vec4 &color, const Vec4 &secondary) {
    // §2.11.1: x_w = (p_x/2)·x_d + o_x; y flipped: measured from the top row.
    const float inv_w = 1.0f / v.clip[3];
    const float xd = v.clip[0] * inv_w, yd = v.clip[1] * inv_w, zd = v.clip[2] * inv_w;
    const float half_w = static_cast<float>(ctx.viewport[2]) * 0.5f;
    const float half_h = static_cast<float>(ctx.viewport[3]) * 0.5f;
    const float ox = static_cast<float>(ctx.viewport[0]) + half_w;
    const float oy_up = static_cast<float>(ctx.viewport[1]) + half_h;
    const float n = static_cast<float>(ctx.depth_range[0]), f = static_cast<float>(ctx.depth_range[1]);
    WindowVertex w;
    w.x = xd * half_w + ox;
    w.y = yd * -half_h + (static_cast<float>(ctx.height) - oy_up);
    w.z = zd * ((f - n) * 0.5f) + (n + f) * 0.5f;
    w.inv_w = inv_w;
    w.color = color;
    w.secondary = secondary;
    return w;
}

void raster_triangle(Context &ctx, const WindowVertex &a, const WindowVertex &b, const WindowVertex &c) {
    const WindowVertex *v[3] = {&a, &b, &c};
    // Fixed-point vertices.
    long long X[3], Y[3];
    for (int i = 0; i < 3; i++) {
        X[i] = std::lrint(v[i]->x * kOne);
        Y[i] = std::lrint(v[i]->y * kOne);
    }
    // Twice the signed area in fixed point; zero area covers nothing.
    const long long area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return;
    const int sign = area2 > 0 ? 1 : -1;

    // Edge i runs from vertex i to vertex i+1; E_i(p) > 0 inside.
    struct Edge { long long dx, dy, x0, y0; bool top_left; };
    Edge e[3];
    for (int i = 0; i < 3; i++) {
        const int j = (i + 1) % 3;
        e[i].dx = (X[j] - X[i]) * sign;
        e[i].dy = (Y[j] - Y[i]) * sign;
        e[i].x0 = X[i];
        e[i].y0 = Y[i];
        // With y down and E = dx·(py−y0) − dy·(px−x0) > 0 inside: a top edge
        // is horizontal with the inside below it (dy == 0, dx < 0 here
        // means inside has larger y); a left edge goes up (dy < 0).
        e[i].top_left = (e[i].dy == 0 && e[i].dx < 0) || e[i].dy < 0;
    }
    auto inside = [&](long long px, long long py) {
        for (const Edge &E : e) {
            const long long d = E.dx * (py - E.y0) - E.dy * (px - E.x0);
            if (d < 0 || (d == 0 && !E.top_left)) return false;
        }
        return true;
    };

    // Bounding box in pixels, clipped to the framebuffer.
    const long long minx = std::min({X[0], X[1], X[2]}), maxx = std::max({X[0], X[1], X[2]});
    const long long miny = std::min({Y[0], Y[1], Y[2]}), maxy = std::max({Y[0], Y[1], Y[2]});
    const int x0 = std::max<long long>(0, (minx - kOne / 2) >> kSubpixelBits);
    const int x1 = std::min<long long>(ctx.width - 1, (maxx + kOne / 2) >> kSubpixelBits);
    const int y0 = std::max<long long>(0, (miny - kOne / 2) >> kSubpixelBits);
    const int y1 = std::min<long long>(ctx.height - 1, (maxy + kOne / 2) >> kSubpixelBits);
    if (x0 > x1 || y0 > y1) return;

    // Attribute planes from the float vertex positions.
    const float dx01 = v[0]->x - v[1]->x, dy01 = v[0]->y - v[1]->y;
    const float dx20 = v[2]->x - v[0]->x, dy20 = v[2]->y - v[0]->y;
    const float one_over_area = 1.0f / (dx01 * dy20 - dx20 * dy01);
    const bool perspective = !(a.inv_w == 1.0f && b.inv_w == 1.0f && c.inv_w == 1.0f);
    const float w_values[3] = {a.inv_w, b.inv_w, c.inv_w};
    const Plane w_plane = make_plane(v, w_values, one_over_area);
    Plane color_plane[4];
    for (int k = 0; k < 4; k++) {
        float values[3];
        for (int i = 0; i < 3; i++) values[i] = v[i]->color[k] * (perspective ? v[i]->inv_w : 1.0f);
        color_plane[k] = make_plane(v, values, one_over_area);
    }
    const bool secondary = uses_secondary(ctx);
    Plane secondary_plane[3];
    if (secondary) {
        for (int k = 0; k < 3; k++) {
            float values[3];
            for (int i = 0; i < 3; i++) values[i] = v[i]->secondary[k] * (perspective ? v[i]->inv_w : 1.0f);
            secondary_plane[k] = make_plane(v, values, one_over_area);
        }
    }
    const float z_values[3] = {a.z, b.z, c.z};
    const Plane z_plane = make_plane(v, z_values, one_over_area);

    for (int py = y0; py <= y1; py++) {
        const long long sy = static_cast<long long>(py) * kOne + kOne / 2;
        for (int px = x0; px <= x1; px++) {
            const long long sx = static_cast<long long>(px) * kOne + kOne / 2;
            if (!inside(sx, sy)) continue;
            Vec4 col;
            const float w = perspective ? 1.0f / w_plane.at(px, py) : 1.0f;
            for (int k = 0; k < 4; k++) col[k] = color_plane[k].at(px, py) * w;
            if (secondary) {
                Vec4 s2{0, 0, 0, 0};
                for (int k = 0; k < 3; k++) s2[k] = secondary_plane[k].at(px, py) * w;
                col = color_sum(col, s2);
            }
            fragment(ctx, px, py, depth24(z_plane.at(px, py)), col);
        }
    }
}

void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, const Vec4 &flat_color,
                 const Vec4 &flat_secondary) {
    // §3.4.1, the diamond-exit rule for width 1: a fragment at pixel (x, y)
    // is produced when the segment leaves the diamond |dx| + |dy| < ½
    // around the pixel centre. Stepping along the major axis, this is the
    // pixel whose centre is nearest to the line at each major coordinate
    // centre, half-open at the end point.
    const float dx = b.x - a.x, dy = b.y - a.y;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const float len = x_major ? dx : dy;
    if (len == 0.0f) return;
    const float start = x_major ? a.x : a.y, end = x_major ? b.x : b.y;
    const int step = len > 0 ? 1 : -1;
    // Major-axis pixel centres c + 0.5 in [start, end) (or (end, start]).
    int first = static_cast<int>(std::floor(start - 0.5f)) + (len > 0 ? 1 : 0);
    int last = static_cast<int>(std::ceil(end - 0.5f)) - (len > 0 ? 1 : 0);
    if (len > 0) {
        first = static_cast<int>(std::ceil(start - 0.5f));
        last = static_cast<int>(std::ceil(end - 0.5f)) - 1;
    } else {
        first = static_cast<int>(std::floor(start - 0.5f));
        last = static_cast<int>(std::floor(end - 0.5f)) + 1;
    }
    for (int m = first; step > 0 ? m <= last : m >= last; m += step) {
        const float t = ((static_cast<float>(m) + 0.5f) - start) / len;
        const float minor = x_major ? a.y + t * dy : a.x + t * dx;
        const int mi = static_cast<int>(std::floor(minor));
        const int px = x_major ? m : mi, py = x_major ? mi : m;
        if (px < 0 || py < 0 || px >= ctx.width || py >= ctx.height) continue;
        Vec4 col;
        Vec4 s2;
        for (int k = 0; k < 4; k++) {
            col[k] = flat ? flat_color[k] : a.color[k] + t * (b.color[k] - a.color[k]);
            s2[k] = flat ? flat_secondary[k] : a.secondary[k] + t * (b.secondary[k] - a.secondary[k]);
        }
        if (uses_secondary(ctx)) col = color_sum(col, s2);
        fragment(ctx, px, py, depth24(a.z + t * (b.z - a.z)), col);
    }
}

void raster_point(Context &ctx, const WindowVertex &p) {
    // §3.3: a point of size 1 produces the fragment of the pixel containing it.
    const int px = static_cast<int>(std::floor(p.x)), py = static_cast<int>(std::floor(p.y));
    if (px < 0 || py < 0 || px >= ctx.width || py >= ctx.height) return;
    fragment(ctx, px, py, depth24(p.z), uses_secondary(ctx) ? color_sum(p.color, p.secondary) : p.color);
}

}  // namespace ll::ref
