// The rasterizer's shared pieces (GL 2.1 §3.3-§3.5, as llvmpipe sets them
// up: lp_state_setup.c, lp_setup_line.c, lp_setup_point.c): plane
// equations, the edge rule, the colour over a primitive. raster.cpp
// (triangles) and raster_lines.cpp (points and lines) include it.
//
// Both files are compiled twice: as themselves (a·b + c rounded twice) and as
// raster_fma.cpp and raster_lines_fma.cpp with -mfma (LL_RASTER_FMA: one
// rounding, where llvmpipe's JIT fuses on an FMA CPU), each build in its own
// namespace (LL_RASTER_NS). raster_dispatch.cpp picks one at run time.
#pragma once

#include "float_ops.h"
#include "fragment.h"
#include "pipeline.h"

#ifdef LL_RASTER_FMA
#define LL_RASTER_NS fused
#define LL_FMA(a, b, c) __builtin_fmaf((a), (b), (c))
#else
#define LL_RASTER_NS unfused
#define LL_FMA(a, b, c) ((a) * (b) + (c))
#endif

namespace ll::ref::LL_RASTER_NS {

// A plane a(x,y) = a0 + dadx·x + dady·y, x and y integer pixel indices.
struct Plane {
    float a0 = 0, dadx = 0, dady = 0;
    // llvmpipe evaluates per pixel: fma(dady, y, fma(dadx, x, a0)).
    float at(float x, float y) const { return LL_FMA(dady, y, LL_FMA(dadx, x, a0)); }
};

// §3.9: the colour sum, primary + secondary, clamped. llvmpipe clamps only
// when it writes the colour (to 8 bits), so before fog the sum is taken
// unclamped (`clamp` false): a colour over 1 fogs from above 1.
inline Vec4 color_sum(const Vec4 &primary, const Vec4 &secondary, bool clamp = true) {
    Vec4 c = primary;
    for (int k = 0; k < 3; k++) c[k] = clamp ? clamp01(primary[k] + secondary[k]) : primary[k] + secondary[k];
    return c;
}

// The edge from (Xi, Yi) to (Xj, Yj), in 1/256 pixel: pixel (px, py) is
// inside when c + dcdy·256·py − dcdx·256·px > 0. The +1 bias keeps centres
// exactly on left edges and on (GL-)bottom edges (bottom_edge_rule).
struct Edge {
    long long dcdx, dcdy, c;
};
inline Edge make_edge(long long xi, long long yi, long long xj, long long yj) {
    Edge e;
    e.dcdx = yi - yj;
    e.dcdy = xi - xj;
    e.c = e.dcdx * xi - e.dcdy * yi;
    if (e.dcdx < 0 || (e.dcdx == 0 && e.dcdy < 0)) e.c += 1;
    return e;
}

// ⌊a/b⌋ for b > 0.
inline long long floor_div(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The fragment colour over one primitive: GL_FLAT's constant (the
// provoking vertex's), or planes of the primary and secondary colours
// premultiplied by 1/w and divided back per pixel (perspective-correct);
// then the fog (§3.10), whose coordinate is interpolated under GL_FLAT too.
struct ColorPlanes {
    bool flat = false, perspective = false, secondary = false;
    Fog fog;
    Vec4 constant{}, constant_secondary{};
    Plane w, c[4], s[3], f;
    Vec4 at(float fx, float fy) const {
        // With every 1/w exactly 1 the divide is by exactly 1: skipped, same result.
        const float oow = perspective && (!flat || fog.on) ? 1.0f / w.at(fx, fy) : 1.0f;
        Vec4 col;
        if (flat) {
            col = secondary ? color_sum(constant, constant_secondary, !fog.on) : constant;
        } else {
            for (int k = 0; k < 4; k++) col[k] = c[k].at(fx, fy) * oow;
            if (secondary) {
                Vec4 s2{0, 0, 0, 0};
                for (int k = 0; k < 3; k++) s2[k] = s[k].at(fx, fy) * oow;
                col = color_sum(col, s2, !fog.on);
            }
        }
        return fog.on ? fog.apply(col, f.at(fx, fy) * oow) : col;
    }
};

// `plane_of(value)` builds the primitive's plane of value(vertex).
template <class PlaneOf>
ColorPlanes color_planes(const Context &ctx, bool flat, bool perspective, int face, const WindowVertex &provoking,
                         PlaneOf plane_of) {
    ColorPlanes cp;
    cp.flat = flat || ctx.draw_color_constant;
    cp.perspective = perspective;
    cp.secondary = uses_secondary(ctx);
    cp.fog = fog_of(ctx);
    cp.constant = provoking.color[face];
    cp.constant_secondary = provoking.secondary[face];
    if (flat && !cp.fog.on) return cp;
    cp.w = plane_of([](const WindowVertex &v) { return v.inv_w; });
    if (cp.fog.on) cp.f = plane_of([](const WindowVertex &v) { return v.fog * v.inv_w; });
    if (flat) return cp;
    for (int k = 0; k < 4; k++) cp.c[k] = plane_of([&](const WindowVertex &v) { return v.color[face][k] * v.inv_w; });
    for (int k = 0; k < 3 && cp.secondary; k++)
        cp.s[k] = plane_of([&](const WindowVertex &v) { return v.secondary[face][k] * v.inv_w; });
    return cp;
}

}  // namespace ll::ref::LL_RASTER_NS
