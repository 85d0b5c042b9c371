// The lighting equation (GL 2.1 §2.14.1), term by term, with the lecture's
// symbols beside the specification's:
//
//   c = e_cm                                  I_surfemission
//     + a_cm·a_cs                              k_a·I_a  (global ambient)
//     + Σ_i att_i · spot_i · [ a_cm·a_cli      f_radatten · f_angatten · (k_a·I_la
//                            + (n·VP_i)·d_cm·d_cli        + k_d·I_l·(N·L)
//                            + f_i·(n·ĥ_i)^s_rm·s_cm·s_cli ]  + k_s·I_l·(N·H)^n_s)
//
// computed in float, then clamped to [0,1] (§2.14.8).
#include "pipeline.h"

#include <algorithm>
#include <cmath>

namespace ll::ref {

namespace {

float dot3(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normalize3(float *v) {
    const float len_sq = dot3(v, v);
    if (len_sq > 0) {
        const float inv = 1.0f / std::sqrt(len_sq);
        v[0] *= inv;
        v[1] *= inv;
        v[2] *= inv;
    }
}

}  // namespace

void light_vertex(const Context &ctx, const Vec4 &eye, const float n[3], int face,
                  const Vec4 &current_color, Vec4 &primary, Vec4 &secondary) {
    (void)current_color;  // GL_COLOR_MATERIAL has already written it into the material
    const Material &m = ctx.material[face];
    const bool separate = ctx.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
    float c[3], spec[3] = {0, 0, 0};
    // e_cm + a_cm·a_cs    (I_surfemission + k_a·I_a)
    for (int k = 0; k < 3; k++) c[k] = m.emission[k] + m.ambient[k] * ctx.light_model_ambient[k];

    // The vertex in eye coordinates, dehomogenised for VP (§2.14.1: "V").
    const float V[3] = {eye[0] / eye[3], eye[1] / eye[3], eye[2] / eye[3]};

    for (const Light &l : ctx.lights) {
        if (!l.enabled) continue;
        // VP_i: the unit vector from the vertex to the light (N·L's L).
        float vp[3];
        float att = 1.0f;  // f_radatten
        if (l.position[3] != 0.0f) {
            for (int k = 0; k < 3; k++) vp[k] = l.position[k] / l.position[3] - V[k];
            const float d = std::sqrt(dot3(vp, vp));  // ‖VP_i‖
            // att_i = 1/(k_0i + k_1i·d + k_2i·d²)    (f_radatten = 1/(a0 + a1·d + a2·d²))
            att = 1.0f / (l.constant_attenuation + l.linear_attenuation * d +
                          l.quadratic_attenuation * d * d);
            normalize3(vp);
        } else {
            for (int k = 0; k < 3; k++) vp[k] = l.position[k];
            normalize3(vp);
        }
        // spot_i (f_angatten): (−VP_i·ŝ_dli)^s_rli inside the cone, 0 outside,
        // 1 for a cutoff of 180.
        float spot = 1.0f;
        if (l.spot_cutoff != 180.0f) {
            float sd[3] = {l.spot_direction[0], l.spot_direction[1], l.spot_direction[2]};
            normalize3(sd);
            const float neg_vp[3] = {-vp[0], -vp[1], -vp[2]};
            const float cos_angle = dot3(neg_vp, sd);
            const float cos_cutoff = static_cast<float>(std::cos(l.spot_cutoff * M_PI / 180.0));
            spot = cos_angle > cos_cutoff ? std::pow(cos_angle, l.spot_exponent) : 0.0f;
        }
        const float scale = att * spot;
        if (scale == 0.0f) continue;

        // a_cm·a_cli    (k_a·I_la)
        float term[3];
        for (int k = 0; k < 3; k++) term[k] = m.ambient[k] * l.ambient[k];

        // (n·VP_i)·d_cm·d_cli    (k_d·I_l·(N·L)), n·VP_i clamped at 0
        const float n_dot_vp = dot3(n, vp);
        float s[3] = {0, 0, 0};
        if (n_dot_vp > 0.0f) {
            for (int k = 0; k < 3; k++) term[k] += n_dot_vp * m.diffuse[k] * l.diffuse[k];
            // ĥ_i = normalize(VP_i + (0,0,1)) for an infinite viewer, else
            // normalize(VP_i + unit vector from the vertex to the eye).
            float h[3];
            if (ctx.light_model_local_viewer) {
                float to_eye[3] = {-V[0], -V[1], -V[2]};
                normalize3(to_eye);
                for (int k = 0; k < 3; k++) h[k] = vp[k] + to_eye[k];
            } else {
                h[0] = vp[0];
                h[1] = vp[1];
                h[2] = vp[2] + 1.0f;
            }
            normalize3(h);
            // f_i·(n·ĥ_i)^s_rm·s_cm·s_cli    (k_s·I_l·(N·H)^n_s); f_i = 1 since n·VP_i > 0
            const float n_dot_h = std::max(dot3(n, h), 0.0f);
            const float power = m.shininess == 0.0f ? 1.0f : std::pow(n_dot_h, m.shininess);
            for (int k = 0; k < 3; k++) s[k] = power * m.specular[k] * l.specular[k];
        }
        for (int k = 0; k < 3; k++) {
            if (separate) {
                c[k] += scale * term[k];
                spec[k] += scale * s[k];
            } else {
                c[k] += scale * (term[k] + s[k]);
            }
        }
    }
    // §2.14.8: clamp each component to [0,1]; alpha is d_cm's alpha.
    for (int k = 0; k < 3; k++) {
        primary[k] = std::clamp(c[k], 0.0f, 1.0f);
        secondary[k] = std::clamp(spec[k], 0.0f, 1.0f);
    }
    primary[3] = std::clamp(m.diffuse[3], 0.0f, 1.0f);
    secondary[3] = 0.0f;
}

}  // namespace ll::ref
