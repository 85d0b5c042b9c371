// Rasterization (GL 2.1 §2.11.1, §3.3-§3.5), with llvmpipe's conventions so
// that the reference covers the same pixels with the same values (Mesa 22.3:
// lp_setup_tri.c, lp_state_setup.c, lp_bld_interp.c, draw_llvm.c):
//  - window coordinates with y running down from the top row, as Mesa uses
//    them for window-system framebuffers (the viewport's y is flipped);
//  - vertices snapped to 1/256 pixel after subtracting the half-pixel offset,
//    so pixel (x, y) is sampled at its centre;
//  - a centre exactly on an edge belongs to the triangle for which it is a
//    left or a bottom edge (in GL's y-up terms);
//  - attributes from float plane equations a = a0 + dadx·x + dady·y,
//    perspective-correct through 1/w;
//  - depth to 24 bits by round-to-nearest-even of 16777215·z;
//  - lines as one-pixel-wide parallelograms whose ends follow the
//    diamond-exit rule, points at the pixel holding the snapped point.
#include "float_ops.h"
#include "explain.h"
#include "fragment.h"
#include "pipeline.h"
#include "quirks.h"

#include <algorithm>
#include <climits>
#include <cmath>

// This file is compiled twice: as itself (a·b + c rounded twice) and as
// raster_fma.cpp with -mfma (LL_RASTER_FMA: one rounding, where llvmpipe's
// JIT fuses on an FMA CPU). raster_dispatch.cpp picks one at run time.
#ifdef LL_RASTER_FMA
#define LL_RASTER_NS fused
#define LL_FMA(a, b, c) __builtin_fmaf((a), (b), (c))
#else
#define LL_RASTER_NS unfused
#define LL_FMA(a, b, c) ((a) * (b) + (c))
#endif

namespace ll::ref::LL_RASTER_NS {

namespace {

// A plane a(x,y) = a0 + dadx·x + dady·y, x and y integer pixel indices.
struct Plane {
    float a0 = 0, dadx = 0, dady = 0;
    // llvmpipe evaluates per pixel: fma(dady, y, fma(dadx, x, a0)).
    float at(float x, float y) const { return LL_FMA(dady, y, LL_FMA(dadx, x, a0)); }
};

// lp_state_setup.c: the coefficients from three vertex values.
struct Setup {
    float x0c, y0c, dx01o, dy01o, dx20o, dy20o;
    Plane plane(const float a[3]) const {
        Plane p;
        const float da01 = a[0] - a[1], da20 = a[2] - a[0];
        p.dadx = da01 * dy20o - da20 * dy01o;
        p.dady = da20 * dx01o - da01 * dx20o;
        p.a0 = a[0] - (p.dadx * x0c + p.dady * y0c);
        return p;
    }
};

// §3.9: the colour sum, primary + secondary, clamped. llvmpipe clamps only
// when it writes the colour (to 8 bits), so before fog the sum is taken
// unclamped (`clamp` false): a colour over 1 fogs from above 1.
Vec4 color_sum(const Vec4 &primary, const Vec4 &secondary, bool clamp = true) {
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
Edge make_edge(long long xi, long long yi, long long xj, long long yj) {
    Edge e;
    e.dcdx = yi - yj;
    e.dcdy = xi - xj;
    e.c = e.dcdx * xi - e.dcdy * yi;
    if (e.dcdx < 0 || (e.dcdx == 0 && e.dcdy < 0)) e.c += 1;
    return e;
}

// ⌊a/b⌋ for b > 0.
long long floor_div(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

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

// --shading phong: planes of the lighting-space position and normal (over
// w, as the colours'), and the fragment's colour from light_vertex there.
// Under GL_COLOR_MATERIAL the vertices' colours are interpolated too, and
// take the place of the tracked properties (as a GLSL program's gl_Color:
// common/teach/phong_glsl.cpp), where Gouraud lights each vertex with its own.
struct PhongPlanes {
    bool on = false;
    const Context *ctx = nullptr;
    int face = 0;
    bool secondary = false, color_material = false;
    Fog fog;
    Plane w, p[3], n[3], c[4], f;
    Vec4 at(float fx, float fy) const {
        const float oow = 1.0f / w.at(fx, fy);
        Vec4 eye{p[0].at(fx, fy) * oow, p[1].at(fx, fy) * oow, p[2].at(fx, fy) * oow, 1.0f};
        float normal[3] = {n[0].at(fx, fy) * oow, n[1].at(fx, fy) * oow, n[2].at(fx, fy) * oow};
        normalize_vp(normal);  // Phong: the interpolated normal, made unit again
        if (face == 1)
            for (float &c : normal) c = -c;  // §2.14.1: the back face's colour uses −n
        Vec4 primary, second;
        Material m = ctx->lighting.material[face];
        if (color_material) {
            const Vec4 colour{c[0].at(fx, fy) * oow, c[1].at(fx, fy) * oow, c[2].at(fx, fy) * oow,
                              c[3].at(fx, fy) * oow};
            const GLenum tracks = ctx->lighting.color_material_face, mode = ctx->lighting.color_material_mode;
            if (tracks == GL_FRONT_AND_BACK || (tracks == GL_BACK) == (face == 1)) {
                if (mode == GL_EMISSION) m.emission = colour;
                if (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) m.ambient = colour;
                if (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) m.diffuse = colour;
                if (mode == GL_SPECULAR) m.specular = colour;
            }
        }
        light_fragment(*ctx, derive(const_cast<Context &>(*ctx)), eye, normal, face, primary, second, m);
        Vec4 col = secondary ? color_sum(primary, second, !fog.on) : primary;
        return fog.on ? fog.apply(col, f.at(fx, fy) * oow) : col;
    }
};

template <class PlaneOf>
PhongPlanes phong_planes(const Context &ctx, const ColorPlanes &gouraud, int face, PlaneOf plane_of) {
    PhongPlanes ph;
    ph.on = ctx.config.phong && ctx.lighting.enabled && !gouraud.flat;
    if (!ph.on) return ph;
    ph.ctx = &ctx;
    ph.face = face;
    ph.secondary = gouraud.secondary;
    ph.fog = gouraud.fog;
    ph.fog.fused = false;  // the GLSL program's fog (fragment.h Fog)
    ph.w = plane_of([](const WindowVertex &v) { return v.inv_w; });
    if (ph.fog.on) ph.f = plane_of([](const WindowVertex &v) { return v.fog * v.inv_w; });
    for (int k = 0; k < 3; k++) {
        ph.p[k] = plane_of([&](const WindowVertex &v) { return v.lit_position[k] * v.inv_w; });
        ph.n[k] = plane_of([&](const WindowVertex &v) { return v.lit_normal[k] * v.inv_w; });
    }
    ph.color_material = ctx.lighting.color_material;
    for (int k = 0; k < 4 && ph.color_material; k++)
        ph.c[k] = plane_of([&](const WindowVertex &v) { return v.lit_color[k] * v.inv_w; });
    return ph;
}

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

// The constant part of llvmpipe's setup offset, r·units (lp_state_setup.c
// lp_make_setup_variant_key: key->pgon_offset_units, a float; mrd is
// 1/(2^24 − 1) from util_get_depth_format_mrd, a double). Up to Mesa 25.0 it
// is units·mrd·2, the r = 2/(2^24 − 1) the draw module's offset stage still
// uses (polygon_offset_units). From 26.1 (in 26.1.6's source, not in
// 25.0.7's) it is (units ± 0.5)·mrd: half a unit towards units' sign added
// in float, the product taken in double ("ensure correct rounding if a unorm
// format is used"); units 0 stays 0. Measured on 26.2.6: the depths of every
// GL_POLYGON_OFFSET_FILL case of polygon-offset-depths.
float setup_offset_units(const Context &ctx) {
    if (!llvmpipe_at_least({26, 1})) return polygon_offset_units(ctx);
    const float units = ctx.polygon.offset_units;
    if (units == 0.0f) return 0.0f;
    const float adjusted = units + (units > 0.0f ? 0.5f : -0.5f);
    return static_cast<float>(static_cast<double>(adjusted) * (1.0 / 16777215.0));
}

}  // namespace

WindowVertex to_window(const Context &ctx, const ProcessedVertex &v) {
    // §2.11.1: x_w = (p_x/2)·x_d + o_x. Mesa: scale = (w/2, −h/2, (f−n)/2),
    // translate = (x + w/2, H − (y + h/2), (n+f)/2) for a window-system
    // buffer of height H, and x_w = fma(x_c·(1/w_c), scale, translate); a
    // vertex made by clipping is transformed in C, without the fused add.
    const float oow = 1.0f / v.clip[3];
    const float scale[3] = {0.5f * static_cast<float>(ctx.viewport.rect[2]), -(0.5f * static_cast<float>(ctx.viewport.rect[3])),
                            static_cast<float>(0.5 * (ctx.viewport.depth_range[1] - ctx.viewport.depth_range[0]))};
    const float translate[3] = {
        0.5f * static_cast<float>(ctx.viewport.rect[2]) + static_cast<float>(ctx.viewport.rect[0]),
        static_cast<float>(ctx.height) - (0.5f * static_cast<float>(ctx.viewport.rect[3]) + static_cast<float>(ctx.viewport.rect[1])),
        static_cast<float>(0.5 * (ctx.viewport.depth_range[0] + ctx.viewport.depth_range[1]))};
    float w[3];
    for (int k = 0; k < 3; k++) {
        const float nd = v.clip[k] * oow;
        w[k] = v.from_clipping ? nd * scale[k] + translate[k] : LL_FMA(nd, scale[k], translate[k]);
    }
    WindowVertex out;
    out.x = w[0];
    out.y = w[1];
    out.z = w[2];
    out.inv_w = oow;
    out.color[0] = v.front;
    out.color[1] = v.back;
    out.secondary[0] = v.front_secondary;
    out.secondary[1] = v.back_secondary;
    out.fog = v.fog_coord;
    out.record = v.record;
    for (int k = 0; k < 3; k++) {
        out.lit_position[k] = v.lit_position[k];
        out.lit_normal[k] = v.lit_normal[k];
    }
    out.lit_color = v.lit_color;
    return out;
}

void raster_triangle(Context &ctx, const WindowVertex &a, const WindowVertex &b, const WindowVertex &c, bool flat) {
    const WindowVertex *v[3] = {&a, &b, &c};
    // A NaN or infinite vertex reaches here past the clipper (NaN fails
    // every clip test, so nothing clips it). llvmpipe snaps it to INT_MIN
    // (cvtps2dq) and, measured, draws nothing of such a triangle: nor does
    // the reference.
    for (const WindowVertex *w : v)
        if (!std::isfinite(w->x) || !std::isfinite(w->y)) return;
    // Snap: X = RNE(256·(x − ½)), so pixel (px, py) samples at (256·px, 256·py).
    long long X[3], Y[3];
    for (int i = 0; i < 3; i++) {
        X[i] = std::lrint((v[i]->x - 0.5f) * 256.0f);
        Y[i] = std::lrint((v[i]->y - 0.5f) * 256.0f);
    }
    const long long area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1]);
    if (area == 0) return;  // zero area covers nothing
    // area > 0 is counter-clockwise in GL's window coordinates. A clockwise
    // triangle is drawn with its first two vertices swapped (the provoking
    // third stays); the swap also orders the attribute setup.
    bool ccw = area > 0;
    if (!ccw) {
        std::swap(v[0], v[1]);
        std::swap(X[0], X[1]);
        std::swap(Y[0], Y[1]);
    }
    const bool front = (ctx.polygon.front_face == GL_CCW) == ccw;
    if (ctx.polygon.cull_face && (ctx.polygon.cull_face_mode == GL_FRONT_AND_BACK || (ctx.polygon.cull_face_mode == GL_FRONT) == front))
        return;
    const int face = (front || !ctx.lighting.light_model_two_side || !ctx.lighting.enabled) ? 0 : 1;

    // Edge i runs from vertex i to vertex i+1.
    Edge e[3];
    for (int i = 0; i < 3; i++) e[i] = make_edge(X[i], Y[i], X[(i + 1) % 3], Y[(i + 1) % 3]);
    // The bounding box, exact for this fill rule, clipped to the framebuffer.
    // With the scissor test on, the box is clipped to its rectangle too
    // (§4.1.2: a fragment outside it is discarded).
    long long bx0 = 0, by0 = 0, bx1 = ctx.width - 1, by1 = ctx.height - 1;
    if (ctx.scissor.test) {
        const ScissorBox b = scissor_box(ctx);
        bx0 = std::max(bx0, b.x0);
        by0 = std::max(by0, b.r0);
        bx1 = std::min(bx1, b.x1 - 1);
        by1 = std::min(by1, b.r1 - 1);
    }
    const int x0 = static_cast<int>(std::max<long long>(bx0, std::min({X[0], X[1], X[2]}) >> 8));
    const int x1 = static_cast<int>(std::min<long long>(bx1, (std::max({X[0], X[1], X[2]}) - 1) >> 8));
    const int y0 = static_cast<int>(std::max<long long>(by0, (std::min({Y[0], Y[1], Y[2]}) + 1) >> 8));
    const int y1 = static_cast<int>(std::min<long long>(by1, std::max({Y[0], Y[1], Y[2]}) >> 8));
    if (x0 > x1 || y0 > y1) return;

    // Plane equations from the float window positions (lp_state_setup.c).
    Setup s;
    s.x0c = v[0]->x - 0.5f;
    s.y0c = v[0]->y - 0.5f;
    const float dx01 = v[0]->x - v[1]->x, dy01 = v[0]->y - v[1]->y;
    const float dx20 = v[2]->x - v[0]->x, dy20 = v[2]->y - v[0]->y;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    s.dx20o = dx20 * ooa;
    s.dy20o = dy20 * ooa;
    s.dx01o = dx01 * ooa;
    s.dy01o = dy01 * ooa;
    const bool perspective = !(v[0]->inv_w == 1.0f && v[1]->inv_w == 1.0f && v[2]->inv_w == 1.0f);
    auto plane_of = [&](auto value) {
        const float values[3] = {value(*v[0]), value(*v[1]), value(*v[2])};
        return s.plane(values);
    };
    const Plane z_plane = plane_of([](const WindowVertex &w) { return w.z; });
    // §3.5.5 polygon offset in llvmpipe's setup (lp_state_setup.c
    // lp_do_offset_tri): o = r·units + m·factor (r·units: setup_offset_units),
    // m = max(|∂z/∂x|, |∂z/∂y|) from the setup's cross product, a multiply
    // then an add; o is added to each fragment's depth, which is then clamped
    // (measured: 40 random triangles, 31224 of 31224 24-bit depths equal).
    // Mesa's state tracker hands llvmpipe the offset when any of the three
    // enables is on, and llvmpipe's setup offsets every filled triangle by it
    // (GL 2.1 would offset them under GL_POLYGON_OFFSET_FILL only); a draw
    // with an unfilled face is offset in the draw module instead
    // (primitive.cpp offset_vertices).
    float z_offset = 0.0f;
    if ((ctx.polygon.offset_fill || (any_polygon_offset(ctx) && quirk(QuirkId::OffsetAnyEnable))) &&
        ctx.draw_offset == Context::DrawOffset::Undecided) {
        const float dz01 = v[0]->z - v[1]->z, dz20 = v[2]->z - v[0]->z;
        const float dzdx = std::fabs((dy01 * dz20 - dz01 * dy20) * ooa);
        const float dzdy = std::fabs((dz01 * dx20 - dx01 * dz20) * ooa);
        z_offset = setup_offset_units(ctx) + (dzdx > dzdy ? dzdx : dzdy) * ctx.polygon.offset_factor;
        if (!ctx.polygon.offset_fill && z_offset != 0.0f) quirk_applied(QuirkId::OffsetAnyEnable);
    }
    const ColorPlanes gouraud = color_planes(ctx, flat, perspective, face, *v[2], plane_of);
    const PhongPlanes phong = phong_planes(ctx, gouraud, face, plane_of);
    // The fragment colours: Gouraud's planes, or light_vertex per fragment
    // (--shading phong); the loop is made for each, so that Gouraud's pays
    // no test per pixel.
    auto fill = [&](const auto &colors) {
        for (int py = y0; py <= y1; py++) {
            // Each edge keeps the pixels with A − k·px > 0, A = c + dcdy·256·py,
            // k = dcdx·256: an interval of px, found exactly with integer floor
            // division. Their intersection is this row's span; every pixel in it
            // passes all three edge tests.
            long long lo = x0, hi = x1;
            for (int i = 0; i < 3 && lo <= hi; i++) {
                const long long A = e[i].c + e[i].dcdy * 256 * py, k = e[i].dcdx * 256;
                if (k > 0) hi = std::min(hi, floor_div(A - 1, k));
                else if (k < 0) lo = std::max(lo, floor_div(-A, -k) + 1);
                else if (A <= 0) lo = hi + 1;
            }
            const float fy = static_cast<float>(py);
            const size_t row_at = static_cast<size_t>(py) * ctx.width;
            if (lo > hi) continue;  // an empty span: nothing to cast into px
            for (int px = static_cast<int>(lo); px <= hi; px++) {
                const float fx = static_cast<float>(px);
                const uint32_t depth = depth24(z_plane.at(fx, fy) + z_offset);
                if (explained_pixel(ctx, px, py)) {
                    // --explain's pixel: the slow path, which keeps what it does.
                    explain_primitive(ctx, "triangle", v, 3, face, gouraud.flat, 2, px, py);
                    fragment(ctx, px, py, depth, colors.at(fx, fy));
                    continue;
                }
                // The depth test first (as llvmpipe's early depth test): colours
                // are only computed for fragments that pass. With the alpha test
                // on, the colour decides first (§4.1.4 comes before §4.1.6).
                const size_t at = row_at + px;
                if (ctx.color_buffer.alpha_test) {
                    const Vec4 col = colors.at(fx, fy);
                    if (alpha_test(ctx, col[3]) && stencil_and_depth_test(ctx, at, depth)) write_color(ctx, at, col);
                    continue;
                }
                if (!stencil_and_depth_test(ctx, at, depth)) continue;
                write_color(ctx, at, colors.at(fx, fy));
            }
        }
    };
    if (phong.on)
        fill(phong);
    else
        fill(gouraud);
}

namespace {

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

}  // namespace

void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, int face) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
        return;  // as a NaN triangle: nothing
    // §3.4.1. llvmpipe (lp_setup_line.c) draws a segment as a
    // parallelogram the line width wide across its minor axis, rasterized with
    // the triangles' edge rule, and moves its two ends along the line by
    // the amount that makes it start and stop where GL's diamond-exit rule
    // does. These are the same decisions, in the same float arithmetic.
    float dx = a.x - b.x, dy = a.y - b.y;  // first minus last
    const float len2 = dx * dx + dy * dy;
    if (len2 == 0.0f) return;
    const float one_over_len2 = 1.0f / len2;
    const WindowVertex *v1 = &a, *v2 = &b;  // attributes always use a and b unswapped
    float xd1 = a.x - std::floor(a.x) - 0.5f, yd1 = a.y - std::floor(a.y) - 0.5f;
    float xd2 = b.x - std::floor(b.x) - 0.5f, yd2 = b.y - std::floor(b.y) - 0.5f;
    float off1x = 0, off1y = 0, off2x = 0, off2y = 0;  // shifts of the first and last end
    float coef_dx = dx, coef_dy = dy;                  // the attribute gradient's direction
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    long long X[4], Y[4];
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
    if (x_major) {
        const float slope = dy / dx;
        if (yd2 == -0.5f && dy < 0) yd2 = 0.5f;
        const bool start = draws_start(xd1, yd1, dx, dy, frac(a.y), slope, true);
        const bool end = draws_end(xd2, yd2, dx, dy, frac(b.y), slope, true);
        const bool would_start = positive(-xd1) != positive(dx);
        const bool would_end = lines_23_2 ? (dx < 0 ? xd2 > 0 : xd2 <= 0) : (positive(xd2) == positive(-dx) || xd2 == 0);
        coef_dx = dx * (1 + slope * slope);
        coef_dy = 0;
        if (dx < 0) {  // draw from left to right: the last end is now first
            std::swap(v1, v2);
            if (would_start != start) off2x = -xd1 - 0.5f, off2y = off2x * slope;
            if (would_end != end) off1x = -xd2 - 0.5f, off1y = off1x * slope;
        } else {
            if (would_start != start) off1x = -xd1 + 0.5f, off1y = off1x * slope;
            if (would_end != end) off2x = -xd2 + 0.5f, off2y = off2x * slope;
        }
        const long long x1 = iround((v1->x + off1x - 0.5f) * 256.0f), x2 = iround((v2->x + off2x - 0.5f) * 256.0f);
        const long long y1 = iround((v1->y + off1y - 0.5f) * 256.0f), y2 = iround((v2->y + off2y - 0.5f) * 256.0f);
        const long long xs[4] = {x1, x2, x2, x1}, ys[4] = {y1 - kHalfWidth, y2 - kHalfWidth, y2 + kHalfWidth, y1 + kHalfWidth};
        std::copy(xs, xs + 4, X);
        std::copy(ys, ys + 4, Y);
    } else {
        const float slope = dx / dy;
        if (xd2 == -0.5f && dx < 0) xd2 = 0.5f;
        const bool start = draws_start(xd1, yd1, dx, dy, frac(a.x), slope, false);
        const bool end = draws_end(xd2, yd2, dx, dy, frac(b.x), slope, false);
        const bool would_start = positive(yd1) == positive(dy);
        const bool would_end = lines_23_2 ? (dy > 0 ? yd2 < 0 : yd2 >= 0) : (positive(-yd2) == positive(dy) || yd2 == 0);
        coef_dx = 0;
        coef_dy = dy * (1 + slope * slope);
        if (dy > 0) {  // draw from the top down: the last end is now first
            std::swap(v1, v2);
            if (would_start != start) off2y = -yd1 + 0.5f, off2x = off2y * slope;
            if (would_end != end) off1y = -yd2 + 0.5f, off1x = off1y * slope;
        } else {
            if (would_start != start) off1y = -yd1 - 0.5f, off1x = off1y * slope;
            if (would_end != end) off2y = -yd2 - 0.5f, off2x = off2y * slope;
        }
        const long long x1 = iround((v1->x + off1x - 0.5f) * 256.0f), x2 = iround((v2->x + off2x - 0.5f) * 256.0f);
        const long long y1 = iround((v1->y + off1y - 0.5f) * 256.0f), y2 = iround((v2->y + off2y - 0.5f) * 256.0f);
        const long long xs[4] = {x1 - kHalfWidth, x2 - kHalfWidth, x2 + kHalfWidth, x1 + kHalfWidth}, ys[4] = {y1, y2, y2, y1};
        std::copy(xs, xs + 4, X);
        std::copy(ys, ys + 4, Y);
    }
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
        p.dadx = da * coef_dx * one_over_len2;
        p.dady = da * coef_dy * one_over_len2;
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
