// The rasterizer entry points: the fused build on a CPU with FMA (as
// llvmpipe's JIT on that CPU), the unfused one elsewhere.
#include "float_ops.h"
#include "pipeline.h"

namespace ll::ref {

#define LL_DECLARE(ns)                                                                                       \
    namespace ns {                                                                                           \
    WindowVertex to_window(const Context &ctx, const ProcessedVertex &v);                                     \
    void raster_triangle(Context &ctx, const WindowVertex &a, const WindowVertex &b, const WindowVertex &c,  \
                         bool flat);                                                                         \
    void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, int face);       \
    void raster_point(Context &ctx, const WindowVertex &p, int face);                                        \
    }
LL_DECLARE(fused)
LL_DECLARE(unfused)
#undef LL_DECLARE

WindowVertex to_window(const Context &ctx, const ProcessedVertex &v) {
    return cpu_has_fma() ? fused::to_window(ctx, v) : unfused::to_window(ctx, v);
}
void raster_triangle(Context &ctx, const WindowVertex &a, const WindowVertex &b, const WindowVertex &c, bool flat) {
    cpu_has_fma() ? fused::raster_triangle(ctx, a, b, c, flat) : unfused::raster_triangle(ctx, a, b, c, flat);
}
void raster_line(Context &ctx, const WindowVertex &a, const WindowVertex &b, bool flat, int face) {
    cpu_has_fma() ? fused::raster_line(ctx, a, b, flat, face) : unfused::raster_line(ctx, a, b, flat, face);
}
void raster_point(Context &ctx, const WindowVertex &p, int face) {
    cpu_has_fma() ? fused::raster_point(ctx, p, face) : unfused::raster_point(ctx, p, face);
}
bool uses_secondary(const Context &ctx) {
    return ctx.lighting.enabled && ctx.lighting.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
}

}  // namespace ll::ref
