// Per-fragment operations (GL 2.1 §4.1) on an RGBA8 colour buffer and a
// 24-bit depth buffer: the scissor test, the alpha test, the depth test,
// blending, the masks, the write.
//
// Blending (§4.1.8) is C = C_s·S + C_d·D, computed as llvmpipe computes it
// for 8-bit buffers (lp_bld_blend.c, lp_bld_arit.c lp_build_mul_norm): the
// source is first rounded to 8 bits, each product c·f/255 is rounded (up to
// Mesa 25.0 as (t + (t >> 8) + 128) >> 8 with t = c·f, from 26.1 exactly:
// see mul_norm8), and the two are added with saturation. Measured on Mesa
// 22.3.6 with every source, alpha and destination value: identical for
// GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA in both orders, where exact rounding
// of the formula differs in 24.8% of the cases (by 1). lp_build_blend's
// interpolation of complementary factors (lp_build_lerp) is not what
// llvmpipe does for these buffers in any measured release: on 26.2.6 the
// products, exactly rounded, give alpha-blend's and quirks' pixels.
#include "fragment.h"
#include "quirks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ll::ref {

namespace {

// c·f/255 for 8-bit values, llvmpipe's lp_build_mul_norm (lp_bld_arit.c,
// with lp_build_mul's shortcuts for the factors one and zero). Up to Mesa
// 25.0 it is (t + (t >> 8) + 128) >> 8 with t = c·f, which rounds 24.8% of
// the products one below c·f/255 rounded. From 26.1 (in 26.1.6's source,
// not in 25.0.7's) the 128 is added first and the series term after:
// u = t + 128, (u + (u >> 8)) >> 8, which is c·f/255 rounded to nearest for
// every c and f ("it's critical that we round correctly for accuracy
// against hardware").
int mul_norm8(int c, int f) {
    if (f == 255) return c;
    if (f == 0) return 0;
    const int t = c * f;
    if (llvmpipe_at_least({26, 1})) {
        const int u = t + 0x80;
        return (u + (u >> 8)) >> 8;
    }
    return (t + (t >> 8) + 0x80) >> 8;
}

// §4.1.8, Table 4.2: the four channels' factors for f, as 8-bit values;
// 1 − x is 255 − x.
void factors(GLenum f, const int src[4], const int dst[4], int out[4]) {
    switch (f) {
    case GL_ZERO: for (int k = 0; k < 4; k++) out[k] = 0; return;
    case GL_ONE: for (int k = 0; k < 4; k++) out[k] = 255; return;
    case GL_SRC_COLOR: for (int k = 0; k < 4; k++) out[k] = src[k]; return;
    case GL_ONE_MINUS_SRC_COLOR: for (int k = 0; k < 4; k++) out[k] = 255 - src[k]; return;
    case GL_DST_COLOR: for (int k = 0; k < 4; k++) out[k] = dst[k]; return;
    case GL_ONE_MINUS_DST_COLOR: for (int k = 0; k < 4; k++) out[k] = 255 - dst[k]; return;
    case GL_SRC_ALPHA: for (int k = 0; k < 4; k++) out[k] = src[3]; return;
    case GL_ONE_MINUS_SRC_ALPHA: for (int k = 0; k < 4; k++) out[k] = 255 - src[3]; return;
    case GL_DST_ALPHA: for (int k = 0; k < 4; k++) out[k] = dst[3]; return;
    case GL_ONE_MINUS_DST_ALPHA: for (int k = 0; k < 4; k++) out[k] = 255 - dst[3]; return;
    case GL_SRC_ALPHA_SATURATE:
        for (int k = 0; k < 3; k++) out[k] = std::min(src[3], 255 - dst[3]);
        out[3] = 255;
        return;
    default: for (int k = 0; k < 4; k++) out[k] = 0; return;
    }
}

}  // namespace

void write_color_slow(Context &ctx, size_t at, const Vec4 &color) {
    uint8_t *px = &ctx.color[at * 4];
    int src[4], dst[4], out[4];
    for (int k = 0; k < 4; k++) {
        src[k] = to_unorm8(color[k]);
        dst[k] = px[k];
    }
    // §4.1.8: C = C_s·S + C_d·D, clamped.
    if (ctx.color_buffer.blend) {
        int sf[4], df[4];
        factors(ctx.color_buffer.blend_src, src, dst, sf);
        factors(ctx.color_buffer.blend_dst, src, dst, df);
        for (int k = 0; k < 4; k++) out[k] = std::min(255, mul_norm8(src[k], sf[k]) + mul_norm8(dst[k], df[k]));
    } else {
        for (int k = 0; k < 4; k++) out[k] = src[k];
    }
    // §4.2.2: the colour mask.
    for (int k = 0; k < 4; k++)
        if (ctx.color_buffer.writemask[k]) px[k] = static_cast<uint8_t>(out[k]);
}

void fragment(Context &ctx, int x, int y, uint32_t depth, const Vec4 &color) {
    const size_t at = static_cast<size_t>(y) * ctx.width + x;
    FragmentRecord *rec = nullptr;  // --explain: what happens to this fragment
    if (explained_pixel(ctx, x, y)) {
        rec = &explain_fragment_record();
        rec->colour = color;
        rec->depth = depth;
        rec->depth_enabled = ctx.depth_buffer.test && ctx.has_depth;
        rec->depth_func = ctx.depth_buffer.func;
        rec->depth_stored = ctx.has_depth ? ctx.depth[at] : 0xffffffu;
        rec->blend = ctx.color_buffer.blend;
        rec->blend_src = ctx.color_buffer.blend_src;
        rec->blend_dst = ctx.color_buffer.blend_dst;
        for (int k = 0; k < 4; k++) rec->mask[k] = ctx.color_buffer.writemask[k];
    }
    if (!scissor_test(ctx, x, y)) {
        if (rec) rec->discarded = "the scissor test (outside the scissor rectangle)";
        return;
    }
    if (!alpha_test(ctx, color[3])) {
        if (rec) rec->discarded = "the alpha test";
        return;
    }
    if (!stencil_and_depth_test(ctx, at, depth)) {
        if (rec) {
            rec->depth_passed = false;
            rec->discarded = "the stencil or depth test";
        }
        return;
    }
    if (rec) {
        const uint8_t *px = &ctx.color[at * 4];
        for (int k = 0; k < 4; k++) {
            rec->source[k] = to_unorm8(color[k]);
            rec->destination[k] = px[k];
        }
        if (ctx.color_buffer.blend) {
            factors(ctx.color_buffer.blend_src, rec->source, rec->destination, rec->source_factor);
            factors(ctx.color_buffer.blend_dst, rec->source, rec->destination, rec->destination_factor);
        }
    }
    write_color(ctx, at, color);
    if (rec)
        for (int k = 0; k < 4; k++) rec->written[k] = ctx.color[at * 4 + k];
}

}  // namespace ll::ref
