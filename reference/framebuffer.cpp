// The framebuffer (GL 2.1 §4.2.3): glClear of the colour and depth buffers.
// Colour is RGBA8, depth 24-bit, rows stored from the top row down.
#include "explain.h"
#include "fragment.h"
#include "pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ll::ref {

Context::~Context() {
    if (g_current_context == this) g_current_context = nullptr;
}

Context::Context(int w, int h, bool with_depth, bool with_stencil, Config cfg)
    : width(w), height(h), has_depth(with_depth),
      color(static_cast<size_t>(w) * h * 4, 0),
      depth(with_depth ? static_cast<size_t>(w) * h : 0, 0xffffff),
      has_stencil(with_stencil), stencil(with_stencil ? static_cast<size_t>(w) * h : 0, 0) {
    config = std::move(cfg);
    if (config.explain_x >= 0) explain = std::make_shared<ExplainRecords>();
    modelview.stack.push_back(Mat4{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    projection.stack = modelview.stack;
    texture.stack = modelview.stack;
    viewport.rect[2] = w;
    viewport.rect[3] = h;
    scissor.box[2] = w;
    scissor.box[3] = h;
    // §2.14.1, Table 2.10: LIGHT0's diffuse and specular default to white.
    lighting.lights[0].diffuse = Vec4{1, 1, 1, 1};
    lighting.lights[0].specular = Vec4{1, 1, 1, 1};
}

// §4.2.3: glClear writes every pixel the scissor test passes (all of them
// with the test off), through the colour and depth write masks.
void clear(Context &ctx, GLbitfield mask) {
    long long x0 = 0, y0 = 0, x1 = ctx.width, y1 = ctx.height;  // columns [x0, x1), rows [y0, y1)
    if (explaining() && (mask & GL_COLOR_BUFFER_BIT)) explain_clear() = {true, ctx.color_buffer.clear_value};
    if (ctx.scissor.test) {
        const ScissorBox b = scissor_box(ctx);
        x0 = std::max(x0, b.x0);
        y0 = std::max(y0, b.r0);
        x1 = std::min(x1, b.x1);
        y1 = std::min(y1, b.r1);
        if (x0 >= x1 || y0 >= y1) return;
    }
    const bool whole = x0 == 0 && y0 == 0 && x1 == ctx.width && y1 == ctx.height;
    if (mask & GL_COLOR_BUFFER_BIT) {
        uint8_t c[4];
        for (int k = 0; k < 4; k++)
            c[k] = static_cast<uint8_t>(std::lrint(std::clamp(ctx.color_buffer.clear_value[k], 0.0f, 1.0f) * 255.0f));
        const bool all = ctx.color_buffer.writemask[0] && ctx.color_buffer.writemask[1] && ctx.color_buffer.writemask[2] &&
                         ctx.color_buffer.writemask[3];
        if (all && whole) {
            // One 32-bit pattern, copied across the buffer.
            uint32_t pattern;
            std::memcpy(&pattern, c, 4);
            uint32_t *p = reinterpret_cast<uint32_t *>(ctx.color.data());
            std::fill(p, p + ctx.color.size() / 4, pattern);
        } else {
            for (long long y = y0; y < y1; y++)
                for (long long x = x0; x < x1; x++) {
                    uint8_t *px = &ctx.color[(static_cast<size_t>(y) * ctx.width + static_cast<size_t>(x)) * 4];
                    for (int k = 0; k < 4; k++)
                        if (ctx.color_buffer.writemask[k]) px[k] = c[k];
                }
        }
    }
    if ((mask & GL_STENCIL_BUFFER_BIT) && ctx.has_stencil) {
        // The clear value through the write mask, on 8 bits.
        const uint8_t value = static_cast<uint8_t>(ctx.stencil_buffer.clear_value), keep = static_cast<uint8_t>(~ctx.stencil_buffer.writemask);
        for (long long y = y0; y < y1; y++)
            for (long long x = x0; x < x1; x++) {
                uint8_t &s = ctx.stencil[static_cast<size_t>(y * ctx.width + x)];
                s = static_cast<uint8_t>((s & keep) | (value & ~keep));
            }
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && ctx.has_depth && ctx.depth_buffer.writemask) {
        const double d = std::clamp(ctx.depth_buffer.clear_value, 0.0, 1.0);
        const uint32_t value = static_cast<uint32_t>(std::lrint(d * 16777215.0));
        for (long long y = y0; y < y1; y++)
            std::fill(ctx.depth.begin() + static_cast<std::ptrdiff_t>(y * ctx.width + x0),
                      ctx.depth.begin() + static_cast<std::ptrdiff_t>(y * ctx.width + x1), value);
    }
}

}  // namespace ll::ref
