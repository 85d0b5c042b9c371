// Per-fragment operations (GL 2.1 §4.1) on an RGBA8 colour buffer and a
// 24-bit depth buffer: the depth test, blending, the masks, the write.
// Blending is done on 8-bit values, as llvmpipe does for RGBA8 buffers:
// a product of two 8-bit values is rounded to the nearest 8-bit value.
#include "pipeline.h"

#include <algorithm>
#include <cmath>

namespace ll::ref {

namespace {

// x·y/255 rounded to nearest, for 8-bit x and y.
int mul255(int x, int y) {
    const int t = x * y + 128;
    return (t + (t >> 8)) >> 8;
}

int to_unorm8(float c) {
    const float clamped = std::clamp(c, 0.0f, 1.0f);
    return static_cast<int>(std::lrint(clamped * 255.0f));
}

// §4.1.8, Table 4.2: the factor for channel k (0-3).
int factor(GLenum f, int k, const int src[4], const int dst[4]) {
    switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: return src[k];
    case GL_ONE_MINUS_SRC_COLOR: return 255 - src[k];
    case GL_DST_COLOR: return dst[k];
    case GL_ONE_MINUS_DST_COLOR: return 255 - dst[k];
    case GL_SRC_ALPHA: return src[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 255 - src[3];
    case GL_DST_ALPHA: return dst[3];
    case GL_ONE_MINUS_DST_ALPHA: return 255 - dst[3];
    case GL_SRC_ALPHA_SATURATE: return k == 3 ? 255 : std::min(src[3], 255 - dst[3]);
    default: return 0;
    }
}

bool depth_passes(GLenum func, uint32_t incoming, uint32_t stored) {
    switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return incoming < stored;
    case GL_EQUAL: return incoming == stored;
    case GL_LEQUAL: return incoming <= stored;
    case GL_GREATER: return incoming > stored;
    case GL_NOTEQUAL: return incoming != stored;
    case GL_GEQUAL: return incoming >= stored;
    default: return true;  // GL_ALWAYS
    }
}

}  // namespace

void fragment(Context &ctx, int x, int y, uint32_t depth, const Vec4 &color) {
    const size_t at = static_cast<size_t>(y) * ctx.width + x;
    // §4.1.6: the depth test; with no depth buffer it always passes.
    if (ctx.depth_test && ctx.has_depth) {
        if (!depth_passes(ctx.depth_func, depth, ctx.depth[at])) return;
        if (ctx.depth_writemask) ctx.depth[at] = depth;
    }
    uint8_t *px = &ctx.color[at * 4];
    int src[4], dst[4], out[4];
    for (int k = 0; k < 4; k++) {
        src[k] = to_unorm8(color[k]);
        dst[k] = px[k];
    }
    // §4.1.8: C = C_s·S + C_d·D, clamped.
    if (ctx.blend) {
        for (int k = 0; k < 4; k++) {
            const int s = mul255(src[k], factor(ctx.blend_src, k, src, dst));
            const int d = mul255(dst[k], factor(ctx.blend_dst, k, src, dst));
            out[k] = std::min(255, s + d);
        }
    } else {
        for (int k = 0; k < 4; k++) out[k] = src[k];
    }
    // §4.2.2: the colour mask.
    for (int k = 0; k < 4; k++)
        if (ctx.color_writemask[k]) px[k] = static_cast<uint8_t>(out[k]);
}

}  // namespace ll::ref
