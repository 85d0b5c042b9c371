// The lighting equation (GL 2.1 §2.14.1), term by term, with the lecture's
// symbols beside the specification's:
//
//   c = e_cm + a_cm·a_cs                       I_surfemission + k_a·I_a
//     + Σ_i att_i · spot_i · [ a_cm·a_cli       f_radatten · f_angatten · (k_a·I_la
//                            + (n·VP_i)·d_cm·d_cli        + k_d·I_l·(N·L)
//                            + f_i·(n·ĥ_i)^s_rm·s_cm·s_cli ]  + k_s·I_l·(N·H)^n_s)
//
// Each term is computed with the operations, and in the order, of Mesa's
// fixed-function vertex program on llvmpipe (ffvertex_prog.c build_lighting;
// float_ops.h has the rounding of each operation), then clamped to [0,1]
// (§2.14.8). Lights are summed in increasing index; for each: ambient, then
// diffuse, then specular.
#include "explain.h"
#include "float_ops.h"
#include "fragment.h"
#include "pipeline.h"
#include "quirks.h"

#include <algorithm>
#include <cmath>

namespace ll::ref {

namespace {

// att_i's denominator, k_0 + k_1·d + k_2·d². Mesa's vertex program
// (ffvertex_prog.c calculate_light_attenuation) takes
// fdot3(vec3(1, d, d·d), (k_0, k_1, k_2)) with d = frcp(frsq(d²)); what
// llvmpipe runs is what NIR makes of it. Up to Mesa 25.0 that is
// (k_2·d² + k_1·d) + k_0·(rsq(d²)·d), with d = sqrt(d²) and d² = |d²|: the
// 1 stays a product an ulp or so from 1. On Mesa 26.2 it is
// (k_2·d² + k_0) + k_1·d: the 1 is gone and k_0 is added second. Measured
// on 26.2.6 with GL_FEEDBACK, which reads back the lit vertex colours: bit
// for bit only so at all 7554 vertices of attenuation (k = 0.5, 0.2, 0.15)
// and all 14400 of colored-lights (k_2 or k_1 alone); the vertex program's
// source is the same in 25.0.7 and 26.1.6, the change is in NIR or in
// llvmpipe's options for it (from 26.1, gallivm_nir_options in lp_screen.c
// no longer asks for lower_fdot), not traced further. lightlab's GLSL
// program for --shading phong (common/teach/phong_glsl.cpp) writes the 25.0 form
// itself, so per fragment that form stays on every release.
float attenuation_denominator(const Light &l, float d2, bool vertex_program) {
    const float dist_y = std::sqrt(std::fabs(d2));  // d
    const float dist_z = std::fabs(d2);             // d²
    if (vertex_program && llvmpipe_at_least({26, 2}))
        return (l.quadratic_attenuation * dist_z + l.constant_attenuation) + l.linear_attenuation * dist_y;
    const float dist_x = rsq(d2) * dist_y;          // 1
    return (l.quadratic_attenuation * dist_z + l.linear_attenuation * dist_y) + l.constant_attenuation * dist_x;
}

// e_cm + a_cm·a_cs    (I_surfemission + k_a·I_a): Mesa's scene colour,
// a_cs·a_cm + e_cm, one multiply then one add: on the CPU (state
// STATE_LIGHTMODEL_SCENECOLOR), or in the vertex program when
// GL_COLOR_MATERIAL tracks this face's emission, ambient or diffuse
// (ffvertex_prog.c get_scenecolor, a MAD: float_ops.h mad_vp). The
// program's other MADs: the sums of the terms below.
void scene_color(const Context &ctx, const Material &m, int face, bool fused, float c0[3]) {
    const GLenum tracked = ctx.lighting.color_material_face;
    const bool scene_in_program = fused && ctx.lighting.color_material && ctx.lighting.color_material_mode != GL_SPECULAR &&
                                  (tracked == GL_FRONT_AND_BACK || (tracked == GL_BACK) == (face == 1));
    for (int k = 0; k < 3; k++) c0[k] = mad_vp(ctx.lighting.light_model_ambient[k], m.ambient[k], m.emission[k], scene_in_program);
}

// --explain: the face's inputs and its scene colour.
void keep_face_terms(const Context &ctx, const Derived &d, const Material &m, bool separate, FaceTerms &terms) {
    terms.lights.clear();
    terms.separate = separate;
    terms.local_viewer = ctx.lighting.light_model_local_viewer;
    for (int k = 0; k < 3; k++) terms.eye_direction[k] = d.eye_z[k];
    terms.shininess = m.shininess;
    for (int k = 0; k < 3; k++) terms.light_model_ambient[k] = ctx.lighting.light_model_ambient[k];
    for (int k = 0; k < 3; k++) {
        terms.emission[k] = m.emission[k];
        terms.global_ambient[k] = ctx.lighting.light_model_ambient[k] * m.ambient[k];
        terms.material_ambient[k] = m.ambient[k];
        terms.material_diffuse[k] = m.diffuse[k];
        terms.material_specular[k] = m.specular[k];
    }
}

// One light's factors at the vertex, in the order they are computed.
struct LightFactors {
    float vp[3], d2 = 0;  // VP_i, unit, and the squared distance d² (positional lights)
    bool has_att = false;  // whether att_i · spot_i is other than 1
    float att = 1.0f, spot = 1.0f, cos_angle = 0.0f, radial = 1.0f;  // att_i · spot_i, spot_i, −VP_i·ŝ_dli, att_i
    float n_dot_vp = 0, n_dot_h = 0, h[3] = {0, 0, 0};  // n·VP_i, n·ĥ_i, ĥ_i
    float lit_y = 0, lit_z = 0;  // LIT's diffuse and specular factors
};

// VP_i, the unit vector from the vertex to the light (N·L's L).
void direction_to_light(const LightSetup &s, const float *V, LightFactors &f) {
    if (s.positional) {
        for (int k = 0; k < 3; k++) f.vp[k] = s.position[k] - V[k];
        f.d2 = dp3(f.vp, f.vp);
        const float r = rsq(f.d2);
        for (float &c : f.vp) c *= r;
    } else {
        for (int k = 0; k < 3; k++) f.vp[k] = s.direction[k];
    }
}

// spot_i (f_angatten) = (−VP_i·ŝ_dli)^s_rli when −VP_i·ŝ_dli > cos c_rli, else 0;
// att_i (f_radatten) = 1/(k_0 + k_1·d + k_2·d²), summed as
// attenuation_denominator says. (spot, cos_angle and radial are also
// --explain's terms.)
void spot_and_attenuation(const LightSetup &s, const Light &l, bool vertex_program, LightFactors &f) {
    if (s.spot) {
        const float neg_vp[3] = {-f.vp[0], -f.vp[1], -f.vp[2]};
        f.cos_angle = dp3(neg_vp, s.spot_direction);
        const float inside = s.cos_cutoff < f.cos_angle ? 1.0f : 0.0f;
        f.spot = inside * pow_llvmpipe(std::fabs(f.cos_angle), l.spot_exponent);
        f.att = f.spot;
        f.has_att = true;
    }
    if (s.attenuated) {
        f.radial = 1.0f / attenuation_denominator(l, f.d2, vertex_program);
        f.att = f.has_att ? f.radial * f.att : f.radial;
        f.has_att = true;
    }
}

// n·VP_i and n·ĥ_i.
void half_vector(const Context &ctx, const Derived &d, const LightSetup &s, const float *V, const float n[3],
                 LightFactors &f) {
    f.n_dot_vp = dp3(n, f.vp);
    f.n_dot_h = f.n_dot_vp;
    for (int k = 0; k < 3; k++) f.h[k] = f.vp[k];
    if (d.shininess_zero) return;
    if (ctx.lighting.light_model_local_viewer) {
        // ĥ = normalize(VP − normalize(V)): the direction to the eye is −V.
        float ve[3] = {V[0], V[1], V[2]};
        normalize_vp(ve);
        for (int k = 0; k < 3; k++) f.h[k] = f.vp[k] - ve[k];
        normalize_vp(f.h);
    } else if (!s.positional) {
        for (int k = 0; k < 3; k++) f.h[k] = s.half[k];
    } else {
        for (int k = 0; k < 3; k++) f.h[k] = f.vp[k];
        f.h[2] = f.h[2] + 1.0f;  // VP + (0,0,1)
        normalize_vp(f.h);
    }
    f.n_dot_h = dp3(n, f.h);
}

// LIT: diffuse factor max(n·VP, 0); specular factor (n·ĥ)^s_rm where
// n·VP > 0 (f_i), else 0. With shininess 0 and no attenuation Mesa
// uses 1 where n·VP > 0; with attenuation its LIT sees the replicated
// dot, giving (n·VP)^(n·VP).
void lit(const Derived &d, const Material &m, LightFactors &f) {
    f.lit_y = std::fmax(f.n_dot_vp, 0.0f);
    if (d.shininess_zero && !f.has_att) {
        f.lit_z = 0.0f < f.n_dot_vp ? 1.0f : 0.0f;
    } else {
        const float exponent = d.shininess_zero ? f.n_dot_vp : std::clamp(m.shininess, -128.0f, 128.0f);
        f.lit_z = (0.0f >= f.n_dot_vp) ? 0.0f : pow_llvmpipe(std::fmax(f.n_dot_h, 0.0f), exponent);
    }
}

// The light's terms added to the sums: ambient, then diffuse into c0, then
// specular into spec_acc (c0 itself, or the secondary colour's sum).
void add_light_terms(const Light &l, const Material &m, const LightFactors &f, bool fused, float c0[3],
                     float *spec_acc) {
    for (int k = 0; k < 3; k++) {
        const float ambient = l.ambient[k] * m.ambient[k];    // a_cm·a_cli  (k_a·I_la)
        const float diffuse = l.diffuse[k] * m.diffuse[k];    // d_cm·d_cli  (k_d·I_l)
        const float specular = l.specular[k] * m.specular[k]; // s_cm·s_cli  (k_s·I_l)
        if (f.has_att) {
            c0[k] = mad_vp(f.att, ambient, c0[k], fused);
        } else {
            c0[k] = ambient + c0[k];
        }
        const float y = f.has_att ? f.lit_y * f.att : f.lit_y;
        const float z = f.has_att ? f.lit_z * f.att : f.lit_z;
        c0[k] = mad_vp(y, diffuse, c0[k], fused);
        spec_acc[k] = mad_vp(z, specular, spec_acc[k], fused);
    }
}

// --explain: the same values, kept: this light's part of the colour.
void keep_light_terms(const LightSetup &s, const Light &l, const Material &m, const LightFactors &f,
                      FaceTerms &terms) {
    LightTerms t{};
    t.light = s.index;
    t.positional = s.positional;
    t.is_spot = s.spot;
    for (int k = 0; k < 3; k++) {
        t.vp[k] = f.vp[k];
        t.h[k] = f.h[k];
        t.ambient[k] = l.ambient[k] * m.ambient[k];
        t.diffuse[k] = f.lit_y * (l.diffuse[k] * m.diffuse[k]);
        t.specular[k] = f.lit_z * (l.specular[k] * m.specular[k]);
        t.spot_direction[k] = s.spot_direction[k];
        t.light_ambient[k] = l.ambient[k];
        t.light_diffuse[k] = l.diffuse[k];
        t.light_specular[k] = l.specular[k];
    }
    for (int k = 0; k < 4; k++) t.position[k] = s.position[k];
    t.distance = s.positional ? std::sqrt(std::fabs(f.d2)) : 0.0f;
    t.attenuation = f.radial;
    t.spot = f.spot;
    t.cos_angle = f.cos_angle;
    t.cos_cutoff = s.cos_cutoff;
    t.spot_exponent = l.spot_exponent;
    t.cutoff_degrees = l.spot_cutoff;
    t.k[0] = l.constant_attenuation;
    t.k[1] = l.linear_attenuation;
    t.k[2] = l.quadratic_attenuation;
    t.n_dot_l = f.n_dot_vp;
    t.n_dot_h = f.n_dot_h;
    terms.lights.push_back(t);
}

// The equation above: the scene colour, then each light's terms summed,
// then the clamp.
void light(const Context &ctx, const Derived &d, const Vec4 &eye, const float n[3], int face, Vec4 &primary,
           Vec4 &secondary, FaceTerms *terms, const Material *material, bool vertex_program) {
    const Material &m = material ? *material : ctx.lighting.material[face];
    const bool separate = ctx.lighting.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
    const float *V = eye.data();  // the vertex in lighting space (w = 1)
    float c0[3], c1[3] = {0, 0, 0};
    const bool fused = vertex_program && llvmpipe_at_least({26, 2});
    scene_color(ctx, m, face, fused, c0);
    float *spec_acc = separate ? c1 : c0;
    if (terms) keep_face_terms(ctx, d, m, separate, *terms);

    for (const LightSetup &s : d.lights) {
        const Light &l = ctx.lighting.lights[s.index];
        LightFactors f;
        direction_to_light(s, V, f);
        spot_and_attenuation(s, l, vertex_program, f);
        half_vector(ctx, d, s, V, n, f);
        lit(d, m, f);
        add_light_terms(l, m, f, fused, c0, spec_acc);
        if (terms) keep_light_terms(s, l, m, f, *terms);
    }
    // §2.14.8: clamp to [0,1]; alpha is d_cm's alpha (the secondary's is 1).
    for (int k = 0; k < 3; k++) {
        primary[k] = clamp01(c0[k]);
        secondary[k] = clamp01(c1[k]);
    }
    primary[3] = clamp01(m.diffuse[3]);
    secondary[3] = 1.0f;
    if (terms) {
        for (int k = 0; k < 3; k++) terms->sum[k] = c0[k] + (separate ? c1[k] : 0.0f);
        terms->colour = primary;
        terms->secondary = separate ? secondary : Vec4{0, 0, 0, 0};
    }
}

}  // namespace

void light_vertex(const Context &ctx, const Derived &d, const Vec4 &eye, const float n[3], int face,
                  Vec4 &primary, Vec4 &secondary, FaceTerms *terms, const Material *material) {
    light(ctx, d, eye, n, face, primary, secondary, terms, material, true);
}

void light_fragment(const Context &ctx, const Derived &d, const Vec4 &eye, const float n[3], int face,
                    Vec4 &primary, Vec4 &secondary, const Material &material) {
    light(ctx, d, eye, n, face, primary, secondary, nullptr, &material, false);
}

}  // namespace ll::ref
