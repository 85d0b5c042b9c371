// The framebuffer (GL 2.1 §4.2.3): glClear of the colour and depth buffers.
// Colour is RGBA8, depth 24-bit, rows stored from the top row down.
#include "pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ll::ref {

Context::Context(int w, int h, bool depth_buffer)
    : width(w), height(h), has_depth(depth_buffer),
      color(static_cast<size_t>(w) * h * 4, 0),
      depth(depth_buffer ? static_cast<size_t>(w) * h : 0, 0xffffff) {
    modelview.stack.push_back(Mat4{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    projection.stack = modelview.stack;
    texture.stack = modelview.stack;
    viewport[2] = w;
    viewport[3] = h;
    // §2.14.1, Table 2.10: LIGHT0's diffuse and specular default to white.
    lights[0].diffuse = Vec4{1, 1, 1, 1};
    lights[0].specular = Vec4{1, 1, 1, 1};
}

void clear(Context &ctx, GLbitfield mask) {
    if (mask & GL_COLOR_BUFFER_BIT) {
        uint8_t c[4];
        for (int k = 0; k < 4; k++)
            c[k] = static_cast<uint8_t>(std::lrint(std::clamp(ctx.clear_color[k], 0.0f, 1.0f) * 255.0f));
        const bool all = ctx.color_writemask[0] && ctx.color_writemask[1] && ctx.color_writemask[2] &&
                         ctx.color_writemask[3];
        if (all) {
            // One 32-bit pattern, copied across the buffer.
            uint32_t pattern;
            std::memcpy(&pattern, c, 4);
            uint32_t *p = reinterpret_cast<uint32_t *>(ctx.color.data());
            std::fill(p, p + ctx.color.size() / 4, pattern);
        } else {
            for (size_t i = 0; i < ctx.color.size(); i += 4)
                for (int k = 0; k < 4; k++)
                    if (ctx.color_writemask[k]) ctx.color[i + k] = c[k];
        }
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && ctx.has_depth && ctx.depth_writemask) {
        const double d = std::clamp(ctx.clear_depth, 0.0, 1.0);
        std::fill(ctx.depth.begin(), ctx.depth.end(), static_cast<uint32_t>(std::lrint(d * 16777215.0)));
    }
}

}  // namespace ll::ref
