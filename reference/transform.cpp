// The vertex stage (GL 2.1 §2.11, §2.14): object → eye → clip coordinates,
// the eye normal, and the colours the lighting equation gives (lighting.cpp).
//
// The arithmetic is Mesa's fixed-function vertex program as llvmpipe runs
// it (ffvertex_prog.c, Mesa 22.3): clip = (P·M)·v with P·M formed on the
// CPU, sums in the order of the program's MUL/MAD chain, normals by Mesa's
// inverse of M (which for a rotation is its transpose), and lighting in
// object coordinates when nothing needs eye coordinates.
#include "float_ops.h"
#include "explain.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"

#include <cmath>

namespace ll::ref {

// The state the vertex stage derives from the GL state (Derived), kept
// until the next state change.
const Derived &derive(Context &ctx) {
    Derived &d = ctx.derived;
    if (d.valid) return d;
    const Mat4 &mv = ctx.modelview.stack.back();
    d.mvp = multiply(ctx.projection.stack.back(), mv);
    const MatrixKind kind = analyse(mv);
    d.inverse = mesa_inverse(mv, kind);

    // Eye coordinates are needed for positional lights, spotlights, separate
    // specular, a local viewer, or a modelview that changes lengths; else
    // Mesa lights in object coordinates (light.c _mesa_update_lighting).
    bool need_eye = ctx.lighting.light_model_local_viewer || ctx.lighting.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
    for (const Light &l : ctx.lighting.lights)
        if (l.enabled && (l.position[3] != 0.0f || l.spot_cutoff != 180.0f)) need_eye = true;
    if (ctx.lighting.enabled && !kind.length_preserving()) need_eye = true;
    d.eye_space = need_eye;

    // GL_RESCALE_NORMAL: f = 1/sqrt(m⁻¹₃₁² + m⁻¹₃₂² + m⁻¹₃₃²) (light.c update_modelview_scale).
    d.normal_scale = 1.0f;
    if (!kind.length_preserving()) {
        float f = d.inverse[2] * d.inverse[2] + d.inverse[6] * d.inverse[6] + d.inverse[10] * d.inverse[10];
        if (f < 1e-12f) f = 1.0f;
        d.normal_scale = need_eye ? 1.0f / std::sqrt(f) : std::sqrt(f);
    }
    if (need_eye) {
        d.eye_z[0] = 0, d.eye_z[1] = 0, d.eye_z[2] = 1;
    } else {
        d.eye_z[0] = mv[2], d.eye_z[1] = mv[6], d.eye_z[2] = mv[10];  // TRANSFORM_NORMAL((0,0,1), M)
    }
    d.shininess_zero = ctx.lighting.material[0].shininess == 0.0f &&
                       (!ctx.lighting.light_model_two_side || ctx.lighting.material[1].shininess == 0.0f);

    d.lights.clear();
    for (int i = 0; i < kMaxLights; i++) {
        const Light &l = ctx.lighting.lights[i];
        if (!l.enabled) continue;
        LightSetup s{};
        s.index = i;
        s.positional = l.position[3] != 0.0f;
        s.spot = l.spot_cutoff != 180.0f;
        s.attenuated = s.positional && (l.constant_attenuation != 1.0f || l.linear_attenuation != 0.0f ||
                                        l.quadratic_attenuation != 0.0f);
        Vec4 p = l.position;
        if (!need_eye) p = transform(d.inverse, p);  // Mesa's TRANSFORM_POINT by the inverse
        if (s.positional) {
            const float w_inv = 1.0f / p[3];
            for (int k = 0; k < 3; k++) p[k] *= w_inv;
        }
        for (int k = 0; k < 4; k++) s.position[k] = p[k];
        for (int k = 0; k < 3; k++) s.direction[k] = p[k];
        normalize_cpu(s.direction);
        for (int k = 0; k < 3; k++) s.half[k] = s.direction[k] + d.eye_z[k];
        normalize_cpu(s.half);
        for (int k = 0; k < 3; k++) s.spot_direction[k] = l.spot_direction[k];
        normalize_cpu(s.spot_direction);
        normalize_cpu(s.spot_direction);
        // cos(cutoff): the angle in double, cosf of it, clamped at 0 (light.c).
        const float c = std::cos(static_cast<float>(l.spot_cutoff * M_PI / 180.0));
        s.cos_cutoff = c < 0.0f ? 0.0f : c;
        d.lights.push_back(s);
    }
    // §2.12: (p1 p2 p3 p4)·P⁻¹, as Mesa keeps the planes in clip
    // coordinates (_ClipUserPlane; _mesa_transform_vector, row by column).
    d.user_planes.clear();
    bool any_plane = false;
    for (bool on : ctx.transform.clip_plane_enabled) any_plane |= on;
    if (any_plane) {
        const Mat4 &p = ctx.projection.stack.back();
        const Mat4 p_inv = mesa_inverse(p, analyse(p));
        for (int i = 0; i < kMaxClipPlanes; i++)
            if (ctx.transform.clip_plane_enabled[i]) d.user_planes.push_back(row_times(ctx.transform.clip_plane[i], p_inv));
    }
    d.valid = true;
    return d;
}

namespace {

// §3.10: the fog coordinate, the eye distance |z_e| (Mesa's default
// GL_EYE_PLANE_ABSOLUTE_NV). Mesa's vertex program takes z_e from the eye
// position when its lighting has computed one (a positional light or a
// local viewer: the MUL/MAD chain of transform()), else from a DP4 of the
// vertex with the modelview's third row, summed last component first
// (ffvertex_prog.c get_eye_position_z, NIR's lower_fdot). The rule is
// Mesa's source: the two sums differ so rarely in a bit that matters that
// 1000 random programs (ci/fuzz) give the same pixels with either.
float fog_coordinate(const Context &ctx, const Vec4 &v, const Vec4 &eye) {
    bool eye_position = ctx.lighting.enabled && ctx.lighting.light_model_local_viewer;
    for (const Light &l : ctx.lighting.lights) eye_position = eye_position || (ctx.lighting.enabled && l.enabled && l.position[3] != 0.0f);
    if (eye_position) return std::fabs(eye[2]);
    const Mat4 &m = ctx.modelview.stack.back();  // column-major: row 2 is m[2], m[6], m[10], m[14]
    return std::fabs(((m[14] * v[3] + m[10] * v[2]) + m[6] * v[1]) + m[2] * v[0]);
}

// Whether lightlab's GLSL program (not Mesa's fixed-function one) computes
// this vertex under --shading phong: the program is in use for lit, smooth
// draws of filled primitives with a face filled (common/teach/phong_glsl.cpp
// phong_applies, before_draw). Inside glBegin/glEnd the primitive is known;
// an array draw's vertices are taken to be filled ones (their mode reaches
// the vertex stage only after it: vertex.cpp draw_indices).
bool phong_program_vertex(const Context &ctx) {
    if (!ctx.config.phong || !ctx.lighting.enabled || ctx.lighting.shade_model != GL_SMOOTH) return false;
    if (ctx.polygon.mode[0] != GL_FILL && ctx.polygon.mode[1] != GL_FILL) return false;
    return !ctx.in_begin_end || (ctx.begin_mode >= GL_TRIANGLES && ctx.begin_mode <= GL_POLYGON);
}

}  // namespace

ProcessedVertex process_vertex(Context &ctx, const VertexInput &in) {
    ProcessedVertex out;
    const Derived &d = derive(ctx);
    // After derive(): Mesa computes the matrices on the CPU, in full floats;
    // the vertex stage runs with denormals flushed.
    const FlushDenormals ftz;
    const Vec4 &v = in.position;
    // §2.11: clip = P·M·v. Mesa: ((x·C0 + y·C1) + z·C2) + w·C3 with C = P·M.
    // The program's MADs fused (float_ops.h mad_vp) on Mesa 26.2, but not in
    // lightlab's GLSL program for --shading phong (common/teach/phong_glsl.cpp),
    // which draws lit, smooth, filled primitives there (measured: with
    // this vertex's position fused, 10 pixels of 7 Phong programs differ).
    const bool fused = llvmpipe_at_least({26, 2}) && !phong_program_vertex(ctx);
    out.clip = transform(d.mvp, v, fused);
    out.eye = transform(ctx.modelview.stack.back(), v, fused);
    out.fog_coord = fog_coordinate(ctx, v, out.eye);
    VertexRecord *rec = nullptr;  // --explain's record of this vertex
    if (explaining()) {
        out.record = explain_new_vertex();
        rec = &explain_vertices()[out.record];
        rec->object = v;
        rec->eye = out.eye;
        rec->current_colour = in.color;
        for (int k = 0; k < 3; k++) rec->normal_given[k] = in.normal[k];
    }

    if (!ctx.lighting.enabled) {
        // §2.14: with lighting off the colour is the current colour, clamped.
        for (int k = 0; k < 4; k++) out.front[k] = out.back[k] = clamp01(in.color[k]);
        if (rec) rec->face[0].colour = rec->face[1].colour = out.front;
        return out;
    }
    // §2.11.3: n_e = n·M⁻¹, i.e. component k = n · (column k of M⁻¹), as a DP3.
    // Object-space lighting: the normal as given, the vertex as given.
    float n[3];
    for (int k = 0; k < 3; k++) n[k] = d.eye_space ? dp3(in.normal, &d.inverse[4 * k]) : in.normal[k];
    const Vec4 &eye = d.eye_space ? out.eye : v;
    if (ctx.transform.normalize) {
        normalize_vp(n);  // GL_NORMALIZE wins over GL_RESCALE_NORMAL
    } else if (ctx.transform.rescale_normal == d.eye_space) {
        // Mesa multiplies by the rescale factor when both hold (or by 1).
        for (float &c : n) c *= ctx.transform.rescale_normal ? d.normal_scale : 1.0f;
    }
    if (rec) {
        rec->lit = true;
        rec->two_sided = ctx.lighting.light_model_two_side;
        rec->eye_space = d.eye_space;
        for (int k = 0; k < 3; k++) rec->normal_used[k] = n[k];
    }
    for (int k = 0; k < 3; k++) {
        out.lit_position[k] = eye[k];
        out.lit_normal[k] = n[k];
    }
    out.lit_color = in.color;
    light_vertex(ctx, d, eye, n, 0, out.front, out.front_secondary, rec ? &rec->face[0] : nullptr);
    if (ctx.lighting.light_model_two_side) {
        // §2.14.1: the back colour uses the back material and −n.
        const float nb[3] = {-n[0], -n[1], -n[2]};
        light_vertex(ctx, d, eye, nb, 1, out.back, out.back_secondary, rec ? &rec->face[1] : nullptr);
    } else {
        if (rec) rec->face[1] = rec->face[0];
        out.back = out.front;
        out.back_secondary = out.front_secondary;
    }
    return out;
}

}  // namespace ll::ref
