// Per-fragment operations (GL 2.1 §4.1), the parts the rasterizer calls for
// every pixel, inline. fragment.cpp has the rest and documents the stage.
#pragma once

#include "explain.h"
#include "float_ops.h"
#include "pipeline.h"
#include "quirks.h"

#include <cmath>

namespace ll::ref {


// §4.1.6 the depth test for the pixel at `at` (y·width + x); writes the
// depth when it passes and writing is on. With no depth buffer it passes.
inline bool depth_test(Context &ctx, size_t at, uint32_t depth) {
    if (!ctx.depth_buffer.test || !ctx.has_depth) return true;
    const uint32_t stored = ctx.depth[at];
    bool pass;
    switch (ctx.depth_buffer.func) {
    case GL_NEVER: pass = false; break;
    case GL_LESS: pass = depth < stored; break;
    case GL_EQUAL: pass = depth == stored; break;
    case GL_LEQUAL: pass = depth <= stored; break;
    case GL_GREATER: pass = depth > stored; break;
    case GL_NOTEQUAL: pass = depth != stored; break;
    case GL_GEQUAL: pass = depth >= stored; break;
    default: pass = true; break;  // GL_ALWAYS
    }
    if (pass && ctx.depth_buffer.writemask) ctx.depth[at] = depth;
    return pass;
}

// §4.1.2 the scissor rectangle as stored columns [x0, x1) and rows [r0, r1)
// (rows run from the top, GL's y from the bottom), not yet cut to the buffer.
struct ScissorBox {
    long long x0, x1, r0, r1;
};
inline ScissorBox scissor_box(const Context &ctx) {
    const long long x = ctx.scissor.box[0], y = ctx.scissor.box[1], w = ctx.scissor.box[2], h = ctx.scissor.box[3];
    return {x, x + w, ctx.height - (y + h), ctx.height - y};
}

// §4.1.2 the scissor test for the pixel at column x, row r (from the top),
// where the rasterizer did not already keep inside the rectangle (lines and
// points; triangles and glClear cut their box to it).
inline bool scissor_test(const Context &ctx, int x, int r) {
    if (!ctx.scissor.test) return true;
    const ScissorBox b = scissor_box(ctx);
    return x >= b.x0 && x < b.x1 && r >= b.r0 && r < b.r1;
}

// §4.1.4 the alpha test: the fragment's alpha, a float as llvmpipe's
// fragment shader leaves it, against the clamped reference value.
inline bool alpha_test(const Context &ctx, float alpha) {
    if (!ctx.color_buffer.alpha_test) return true;
    const float ref = ctx.color_buffer.alpha_ref;
    switch (ctx.color_buffer.alpha_func) {
    case GL_NEVER: return false;
    case GL_LESS: return alpha < ref;
    case GL_EQUAL: return alpha == ref;
    case GL_LEQUAL: return alpha <= ref;
    case GL_GREATER: return alpha > ref;
    case GL_NOTEQUAL: return alpha != ref;
    case GL_GEQUAL: return alpha >= ref;
    default: return true;  // GL_ALWAYS
    }
}

// §4.1.5-§4.1.6 the stencil test, then the depth test, with the stencil
// operation their outcome selects; with the stencil test off (or no stencil
// buffer) the depth test alone. True when the fragment passes both.
inline uint8_t stencil_op(GLenum op, uint8_t s, GLint ref) {
    switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return static_cast<uint8_t>(ref);
    case GL_INCR: return s == 255 ? s : static_cast<uint8_t>(s + 1);
    case GL_DECR: return s == 0 ? s : static_cast<uint8_t>(s - 1);
    case GL_INVERT: return static_cast<uint8_t>(~s);
    case GL_INCR_WRAP: return static_cast<uint8_t>(s + 1);
    case GL_DECR_WRAP: return static_cast<uint8_t>(s - 1);
    default: return s;  // GL_KEEP
    }
}
inline bool stencil_and_depth_test(Context &ctx, size_t at, uint32_t depth) {
    if (!ctx.stencil_buffer.test || !ctx.has_stencil) return depth_test(ctx, at, depth);
    uint8_t &s = ctx.stencil[at];
    const GLint ref = ctx.stencil_buffer.ref < 0 ? 0 : ctx.stencil_buffer.ref > 255 ? 255 : ctx.stencil_buffer.ref;
    const unsigned m = ctx.stencil_buffer.value_mask & 0xffu, r = static_cast<unsigned>(ref) & m, v = s & m;
    bool pass;
    switch (ctx.stencil_buffer.func) {
    case GL_NEVER: pass = false; break;
    case GL_LESS: pass = r < v; break;
    case GL_LEQUAL: pass = r <= v; break;
    case GL_GREATER: pass = r > v; break;
    case GL_GEQUAL: pass = r >= v; break;
    case GL_EQUAL: pass = r == v; break;
    case GL_NOTEQUAL: pass = r != v; break;
    default: pass = true; break;  // GL_ALWAYS
    }
    auto write = [&](GLenum op) {
        const uint8_t keep = static_cast<uint8_t>(~ctx.stencil_buffer.writemask);
        s = static_cast<uint8_t>((s & keep) | (stencil_op(op, s, ref) & ~keep));
    };
    if (!pass) {
        write(ctx.stencil_buffer.fail);
        return false;
    }
    const bool depth_pass = depth_test(ctx, at, depth);
    write(depth_pass ? ctx.stencil_buffer.zpass : ctx.stencil_buffer.zfail);
    return depth_pass;
}

// A depth to 24 bits: RNE(fl(z·16777215)) after clamping to [0,1], where a
// NaN is 0 (llvmpipe clamps the fragment depth so; measured: the edges of a
// zero-area triangle, whose polygon offset is NaN, pass GL_LESS everywhere).
inline uint32_t depth24(float z) {
    const float c = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    return static_cast<uint32_t>(std::lrint(c * 16777215.0f));
}

// A colour component to 8 bits: RNE(fl(255·c)) after clamping (lp_bld_conv.c).
inline int to_unorm8(float c) { return static_cast<int>(std::lrint(clamp01(c) * 255.0f)); }

// §3.10 fog, as Mesa hands it to llvmpipe: the constants Mesa computes on
// the CPU (prog_statevars.c, STATE_FOG_PARAMS_OPTIMIZED) and the fragment
// program's arithmetic on them (st_nir_lower_fog.c), per fragment from the
// interpolated fog coordinate c = |z_e|:
//   GL_LINEAR  f = (e − c)/(e − s)  as  c·(−1/(e − s)) + e/(e − s)
//              (with s = e Mesa takes −1/(e − s) as 1: f = c − e);
//   GL_EXP     f = e^(−d·c)         as  2^(−(c·(d/ln 2)))
//   GL_EXP2    f = e^(−(d·c)²)      as  2^(−(c·(d/√ln 2))²)
// f clamped to [0, 1]; then C = C_f·(1 − f) + C_r·f for red, green and blue
// (alpha keeps C_r's), each product and sum rounded on its own: the lerp as
// NIR lowers it for llvmpipe (measured: C_f + f·(C_r − C_f) differs by 1 at
// 1 pixel in 2 of 400 random programs, this form in none). Both are MADs of
// st_nir_lower_fog.c (GL_LINEAR's f, and C_r·f + (C_f·(1 − f))), fused on
// Mesa 26.2 (`fused`, float_ops.h mad_vp: measured, phong-lists' fogged
// pixel); not where lightlab's GLSL program for --shading phong fogs
// (common/teach/phong_glsl.cpp: PhongPlanes clears `fused`).
struct Fog {
    bool on = false, fused = false;
    GLenum mode = GL_EXP;
    float scale = 0, bias = 0;  // GL_LINEAR: −1/(e − s) and e/(e − s); else the density over ln 2 or √ln 2
    Vec4 color{0, 0, 0, 0};
    float factor(float c) const {
        float f;
        if (mode == GL_LINEAR) {
            f = mad_vp(c, scale, bias, fused);
        } else {
            const float t = c * scale;
            f = exp2_llvmpipe(-(mode == GL_EXP ? t : t * t));
        }
        return clamp01(f);
    }
    Vec4 apply(const Vec4 &col, float c) const {
        const float f = factor(c);
        Vec4 out = col;
        for (int k = 0; k < 3; k++) out[k] = mad_vp(col[k], f, color[k] * (1.0f - f), fused);
        return out;
    }
};
inline Fog fog_of(const Context &ctx) {
    Fog fog;
    fog.on = ctx.fog.enabled;
    if (!fog.on) return fog;
    fog.fused = llvmpipe_at_least({26, 2});
    fog.mode = ctx.fog.mode;
    fog.color = ctx.fog.color;
    if (fog.mode == GL_LINEAR) {
        fog.scale = ctx.fog.end == ctx.fog.start ? 1.0f : -1.0f / (ctx.fog.end - ctx.fog.start);
        fog.bias = ctx.fog.end * -fog.scale;
    } else {
        constexpr double kLog2E = 1.4426950408889634074, kOneOverSqrtLn2 = 1.201122408786449815;
        fog.scale = static_cast<float>(ctx.fog.density * (fog.mode == GL_EXP ? kLog2E : kOneOverSqrtLn2));
    }
    return fog;
}

// --shading phong: the lighting of one fragment (raster.cpp PhongPlanes),
// light_vertex's equation as lightlab's GLSL program computes it
// (common/teach/phong_glsl.cpp), with `material` the one at the fragment. It
// departs from light_vertex where Mesa's vertex program and that GLSL
// program do (lighting.cpp attenuation_denominator).
void light_fragment(const Context &ctx, const Derived &d, const Vec4 &eye, const float normal[3], int face,
                    Vec4 &primary, Vec4 &secondary, const Material &material);

// §4.1.8-§4.2.2 blending, the colour mask and the write.
void write_color_slow(Context &ctx, size_t at, const Vec4 &color);
inline void write_color(Context &ctx, size_t at, const Vec4 &color) {
    if (ctx.color_buffer.blend || !(ctx.color_buffer.writemask[0] && ctx.color_buffer.writemask[1] && ctx.color_buffer.writemask[2] && ctx.color_buffer.writemask[3]))
        return write_color_slow(ctx, at, color);
    uint8_t *px = &ctx.color[at * 4];
    for (int k = 0; k < 4; k++) px[k] = static_cast<uint8_t>(to_unorm8(color[k]));
}

}  // namespace ll::ref
