// The vertex stage (GL 2.1 §2.11, §2.14): object → eye → clip coordinates,
// the eye normal, and the colours the lighting equation gives (lighting.cpp).
#include "matrix.h"
#include "pipeline.h"

#include <cmath>

namespace ll::ref {

ProcessedVertex process_vertex(Context &ctx, const VertexInput &in) {
    ProcessedVertex out;
    const Mat4 &mv = ctx.modelview.stack.back();
    const Mat4 &p = ctx.projection.stack.back();
    // §2.11: (x_e y_e z_e w_e)ᵀ = M·(x_o y_o z_o w_o)ᵀ, then clip = P·eye.
    out.eye = transform(mv, in.position);
    out.clip = transform(p, out.eye);

    if (!ctx.lighting) {
        // §2.14: with lighting off the colour is the current colour.
        out.front = out.back = in.color;
        return out;
    }
    // §2.11.3: n_e = n·M⁻¹ (the normal as a row vector times the inverse of
    // the upper-left 3x3 of the modelview).
    const Mat4 inv = inverse(mv);
    float n[3];
    for (int j = 0; j < 3; j++)
        n[j] = in.normal[0] * inv[j * 4 + 0] + in.normal[1] * inv[j * 4 + 1] + in.normal[2] * inv[j * 4 + 2];
    if (ctx.rescale_normal && !ctx.normalize) {
        // §2.11.3: f = 1/sqrt(m31² + m32² + m33²) of M⁻¹'s third column.
        const float f = 1.0f / std::sqrt(inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10]);
        for (float &c : n) c *= f;
    }
    if (ctx.normalize) {
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0)
            for (float &c : n) c /= len;
    }
    light_vertex(ctx, out.eye, n, 0, in.color, out.front, out.front_secondary);
    if (ctx.light_model_two_side) {
        // §2.14.1: the back colour uses the back material and −n.
        const float nb[3] = {-n[0], -n[1], -n[2]};
        light_vertex(ctx, out.eye, nb, 1, in.color, out.back, out.back_secondary);
    } else {
        out.back = out.front;
        out.back_secondary = out.front_secondary;
    }
    return out;
}

}  // namespace ll::ref
