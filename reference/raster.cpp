// Rasterization of triangles (GL 2.1 §2.11.1, §3.5), with llvmpipe's
// conventions so that the reference covers the same pixels with the same
// values (Mesa 22.3: lp_setup_tri.c, lp_state_setup.c, lp_bld_interp.c,
// draw_llvm.c):
//  - window coordinates with y running down from the top row, as Mesa uses
//    them for window-system framebuffers (the viewport's y is flipped);
//  - vertices snapped to 1/256 pixel after subtracting the half-pixel offset,
//    so pixel (x, y) is sampled at its centre;
//  - a centre exactly on an edge belongs to the triangle for which it is a
//    left or a bottom edge (in GL's y-up terms);
//  - attributes from float plane equations a = a0 + dadx·x + dady·y,
//    perspective-correct through 1/w;
//  - depth to 24 bits by round-to-nearest-even of 16777215·z.
// Points and lines: raster_lines.cpp; the pieces both use: raster.h.
#include "raster.h"

#include "explain.h"
#include "quirks.h"

#include <algorithm>
#include <cmath>

namespace ll::ref::LL_RASTER_NS {

namespace {

// lp_state_setup.c: the coefficients from three vertex values.
// (dx01, dy01, dx20, dy20: the edges' float deltas; ooa: 1/(twice the area).)
struct Setup {
    float x0c, y0c, dx01o, dy01o, dx20o, dy20o;
    float dx01, dy01, dx20, dy20, ooa;
    Plane plane(const float a[3]) const {
        Plane p;
        const float da01 = a[0] - a[1], da20 = a[2] - a[0];
        p.dadx = da01 * dy20o - da20 * dy01o;
        p.dady = da20 * dx01o - da01 * dx20o;
        p.a0 = a[0] - (p.dadx * x0c + p.dady * y0c);
        return p;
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

// The triangle on llvmpipe's grid: X = RNE(256·(x − ½)), so pixel (px, py)
// samples at (256·px, 256·py); counter-clockwise (`ccw`) in GL's window
// coordinates, or drawn with its first two vertices swapped (the provoking
// third stays; the swap also orders the attribute setup).
struct SnappedTriangle {
    const WindowVertex *v[3];
    long long X[3], Y[3];
    bool ccw;
};

// false when the triangle covers nothing. A NaN or infinite vertex reaches
// here past the clipper (NaN fails every clip test, so nothing clips it).
// llvmpipe snaps it to INT_MIN (cvtps2dq) and, measured, draws nothing of
// such a triangle: nor does the reference. Zero area covers nothing.
bool snap_triangle(const WindowVertex &a, const WindowVertex &b, const WindowVertex &c, SnappedTriangle &t) {
    t.v[0] = &a;
    t.v[1] = &b;
    t.v[2] = &c;
    for (const WindowVertex *w : t.v)
        if (!std::isfinite(w->x) || !std::isfinite(w->y)) return false;
    for (int i = 0; i < 3; i++) {
        t.X[i] = std::lrint((t.v[i]->x - 0.5f) * 256.0f);
        t.Y[i] = std::lrint((t.v[i]->y - 0.5f) * 256.0f);
    }
    const long long area = (t.X[0] - t.X[1]) * (t.Y[2] - t.Y[0]) - (t.X[2] - t.X[0]) * (t.Y[0] - t.Y[1]);
    if (area == 0) return false;
    t.ccw = area > 0;
    if (!t.ccw) {
        std::swap(t.v[0], t.v[1]);
        std::swap(t.X[0], t.X[1]);
        std::swap(t.Y[0], t.Y[1]);
    }
    return true;
}

// The pixels [x0, x1] × [y0, y1] a triangle may cover.
struct Bounds {
    int x0, x1, y0, y1;
};

// The bounding box, exact for this fill rule, clipped to the framebuffer.
// With the scissor test on, the box is clipped to its rectangle too
// (§4.1.2: a fragment outside it is discarded).
Bounds triangle_bounds(const Context &ctx, const SnappedTriangle &t) {
    const long long *X = t.X, *Y = t.Y;
    long long bx0 = 0, by0 = 0, bx1 = ctx.width - 1, by1 = ctx.height - 1;
    if (ctx.scissor.test) {
        const ScissorBox b = scissor_box(ctx);
        bx0 = std::max(bx0, b.x0);
        by0 = std::max(by0, b.r0);
        bx1 = std::min(bx1, b.x1 - 1);
        by1 = std::min(by1, b.r1 - 1);
    }
    Bounds box;
    box.x0 = static_cast<int>(std::max<long long>(bx0, std::min({X[0], X[1], X[2]}) >> 8));
    box.x1 = static_cast<int>(std::min<long long>(bx1, (std::max({X[0], X[1], X[2]}) - 1) >> 8));
    box.y0 = static_cast<int>(std::max<long long>(by0, (std::min({Y[0], Y[1], Y[2]}) + 1) >> 8));
    box.y1 = static_cast<int>(std::min<long long>(by1, std::max({Y[0], Y[1], Y[2]}) >> 8));
    return box;
}

// Plane equations from the float window positions (lp_state_setup.c).
Setup triangle_setup(const WindowVertex *const v[3]) {
    Setup s;
    s.x0c = v[0]->x - 0.5f;
    s.y0c = v[0]->y - 0.5f;
    s.dx01 = v[0]->x - v[1]->x, s.dy01 = v[0]->y - v[1]->y;
    s.dx20 = v[2]->x - v[0]->x, s.dy20 = v[2]->y - v[0]->y;
    s.ooa = 1.0f / (s.dx01 * s.dy20 - s.dy01 * s.dx20);
    s.dx20o = s.dx20 * s.ooa;
    s.dy20o = s.dy20 * s.ooa;
    s.dx01o = s.dx01 * s.ooa;
    s.dy01o = s.dy01 * s.ooa;
    return s;
}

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
float setup_offset(const Context &ctx, const WindowVertex *const v[3], const Setup &s) {
    float z_offset = 0.0f;
    if ((ctx.polygon.offset_fill || (any_polygon_offset(ctx) && quirk(QuirkId::OffsetAnyEnable))) &&
        ctx.draw_offset == Context::DrawOffset::Undecided) {
        const float dz01 = v[0]->z - v[1]->z, dz20 = v[2]->z - v[0]->z;
        const float dzdx = std::fabs((s.dy01 * dz20 - dz01 * s.dy20) * s.ooa);
        const float dzdy = std::fabs((dz01 * s.dx20 - s.dx01 * dz20) * s.ooa);
        z_offset = setup_offset_units(ctx) + (dzdx > dzdy ? dzdx : dzdy) * ctx.polygon.offset_factor;
        if (!ctx.polygon.offset_fill && z_offset != 0.0f) quirk_applied(QuirkId::OffsetAnyEnable);
    }
    return z_offset;
}

// The fragments of the triangle, row by row, with the fragment colours
// `colors` gives: Gouraud's planes, or light_vertex per fragment
// (--shading phong); the loop is made for each, so that Gouraud's pays no
// test per pixel. `flat` is what --explain reports of the colour.
template <class Colors>
void fill_triangle(Context &ctx, const SnappedTriangle &t, const Edge e[3], const Bounds &box, const Plane &z_plane,
                   float z_offset, const Colors &colors, int face, bool flat) {
    for (int py = box.y0; py <= box.y1; py++) {
        // Each edge keeps the pixels with A − k·px > 0, A = c + dcdy·256·py,
        // k = dcdx·256: an interval of px, found exactly with integer floor
        // division. Their intersection is this row's span; every pixel in it
        // passes all three edge tests.
        long long lo = box.x0, hi = box.x1;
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
                explain_primitive(ctx, "triangle", t.v, 3, face, flat, 2, px, py);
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
    SnappedTriangle t;
    if (!snap_triangle(a, b, c, t)) return;
    const WindowVertex *const *v = t.v;
    const bool front = (ctx.polygon.front_face == GL_CCW) == t.ccw;
    if (ctx.polygon.cull_face && (ctx.polygon.cull_face_mode == GL_FRONT_AND_BACK || (ctx.polygon.cull_face_mode == GL_FRONT) == front))
        return;
    const int face = (front || !ctx.lighting.light_model_two_side || !ctx.lighting.enabled) ? 0 : 1;

    // Edge i runs from vertex i to vertex i+1.
    Edge e[3];
    for (int i = 0; i < 3; i++) e[i] = make_edge(t.X[i], t.Y[i], t.X[(i + 1) % 3], t.Y[(i + 1) % 3]);
    const Bounds box = triangle_bounds(ctx, t);
    if (box.x0 > box.x1 || box.y0 > box.y1) return;

    const Setup s = triangle_setup(v);
    const bool perspective = !(v[0]->inv_w == 1.0f && v[1]->inv_w == 1.0f && v[2]->inv_w == 1.0f);
    auto plane_of = [&](auto value) {
        const float values[3] = {value(*v[0]), value(*v[1]), value(*v[2])};
        return s.plane(values);
    };
    const Plane z_plane = plane_of([](const WindowVertex &w) { return w.z; });
    const float z_offset = setup_offset(ctx, v, s);
    const ColorPlanes gouraud = color_planes(ctx, flat, perspective, face, *v[2], plane_of);
    const PhongPlanes phong = phong_planes(ctx, gouraud, face, plane_of);
    if (phong.on)
        fill_triangle(ctx, t, e, box, z_plane, z_offset, phong, face, gouraud.flat);
    else
        fill_triangle(ctx, t, e, box, z_plane, z_offset, gouraud, face, gouraud.flat);
}

}  // namespace ll::ref::LL_RASTER_NS

#undef LL_RASTER_NS
#undef LL_FMA
