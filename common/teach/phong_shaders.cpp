// --shading phong: the GLSL program (phong_glsl.cpp says why each line is
// what it is: the same equation as the reference's light_vertex, in the
// order of Mesa's fixed-function vertex program).
#include "phong_internal.h"

namespace ll::phong {

// ---------------------------------------------------------------- the GLSL program
// The vertex half: gl_Position as the fixed-function pipeline makes it
// (Mesa's own modelview-projection, formed on the CPU, times the vertex, in
// the same order of multiply-adds), so the same pixels are covered; the
// eye-space position and normal (§2.11.3: n_e = n·M⁻¹, each component a dot
// product with a column of M⁻¹, as the reference's DP3) go to the fragments.
// It lights in eye coordinates always, where Mesa's fixed function (and the
// reference) light in object coordinates when nothing needs eye ones: the
// same equation, other roundings, which changed no pixel of the test suite.
extern const char *const kVertexShader;
const char *const kVertexShader = R"(#version 110
// lightlab --shading phong, the vertex half (common/teach/phong_glsl.cpp).
uniform bool ll_normalize, ll_rescale_normal;  // GL_NORMALIZE, GL_RESCALE_NORMAL
uniform bool ll_lighting;                      // glEnable(GL_LIGHTING)
uniform bool ll_light[8];                      // glEnable(GL_LIGHTi)
uniform bool ll_local_viewer;                  // GL_LIGHT_MODEL_LOCAL_VIEWER
varying vec3 ll_eye;           // the vertex in eye coordinates
varying vec3 ll_normal;        // its normal in eye coordinates, as lighting takes it
varying vec4 ll_color;         // its colour as given, unclamped: GL_COLOR_MATERIAL's
void main() {
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_ClipVertex = eye;  // user clip planes are in eye coordinates
    vec3 n = vec3(dot(gl_Normal, gl_ModelViewMatrixInverse[0].xyz), dot(gl_Normal, gl_ModelViewMatrixInverse[1].xyz),
                  dot(gl_Normal, gl_ModelViewMatrixInverse[2].xyz));
    if (ll_normalize)
        n = n * inversesqrt(dot(n, n));
    else if (ll_rescale_normal)
        n = n * gl_NormalScale;
    ll_eye = eye.xyz;
    ll_normal = n;
    ll_color = gl_Color;
    gl_FrontColor = gl_Color;  // clamped: the unlit colour
    // Which face the fragment is on, from the colour GL selects for it
    // (GL_VERTEX_PROGRAM_TWO_SIDE is on): the same decision as the
    // fixed-function two-sided colour. gl_FrontFacing is not: softpipe's is
    // the other face on a window-system buffer (measured, Mesa 22.3).
    gl_FrontSecondaryColor = vec4(1.0);
    gl_BackSecondaryColor = vec4(0.0);
    // §3.10 the eye distance |z_e|: from the eye position when lighting made
    // one (a positional light, a local viewer), else the modelview's third
    // row times the vertex, as Mesa's fixed-function program does.
    bool from_eye = ll_local_viewer;
    for (int i = 0; i < 8; i++) from_eye = from_eye || (ll_light[i] && gl_LightSource[i].position.w != 0.0);
    from_eye = from_eye && ll_lighting;
    vec4 row2 = vec4(gl_ModelViewMatrix[0][2], gl_ModelViewMatrix[1][2], gl_ModelViewMatrix[2][2],
                     gl_ModelViewMatrix[3][2]);
    gl_FogFragCoord = from_eye ? abs(eye.z) : abs(dot(gl_Vertex, row2));
}
)";

// The fragment half: reference/lighting.cpp's light_vertex, term by term
// and in its order of operations, at the interpolated position and the
// interpolated normal made unit again.
extern const char *const kFragmentShader;
const char *const kFragmentShader = R"(#version 110
// lightlab --shading phong, the fragment half (common/teach/phong_glsl.cpp): GL 2.1
// §2.14.1 per fragment, with the lecture's symbols beside the spec's:
//   c = e_cm + a_cm·a_cs                          I_surfemission + k_a·I_a
//     + Σ_i att_i·spot_i·[a_cm·a_cli                f_radatten·f_angatten·(k_a·I_la
//                         + (n·VP_i)·d_cm·d_cli       + k_d·I_l·(N·L)
//                         + f_i·(n·ĥ_i)^s_rm·s_cm·s_cli]  + k_s·I_l·(N·H)^n_s)
// What GLSL has no built-in for comes as ll_ uniforms, set before each draw.
uniform bool ll_lighting;                 // glEnable(GL_LIGHTING); off: the colour as given
uniform bool ll_light[8];                 // glEnable(GL_LIGHTi)
uniform bool ll_local_viewer, ll_two_side, ll_separate_specular;  // glLightModel
uniform bool ll_color_material;           // glEnable(GL_COLOR_MATERIAL)
uniform int ll_color_material_face, ll_color_material_mode;       // glColorMaterial
uniform bool ll_fog;                      // glEnable(GL_FOG)
uniform int ll_fog_mode;                  // GL_LINEAR, GL_EXP, GL_EXP2
uniform float ll_fog_exp_scale, ll_fog_exp2_scale;  // f = 2^−(c·scale) or 2^−(c·scale)²: Mesa's, from the density
varying vec3 ll_eye;
varying vec3 ll_normal;
varying vec4 ll_color;

// POW as llvmpipe's fixed-function program computes it: 0 at 0, else
// exp2(log2(x)·y) (gallivm's polynomials: the reference's pow_llvmpipe).
float ll_pow(float x, float y) { return x == 0.0 ? 0.0 : exp2(log2(x) * y); }
// The vertex program's normalize: v·RSQ(DP3(v, v)).
vec3 ll_normalize(vec3 v) { return v * inversesqrt(dot(v, v)); }
// Mesa's CPU-side NORMALIZE_3FV (the reference's normalize_cpu).
vec3 ll_normalize_cpu(vec3 v) {
    float len = v.x * v.x + v.y * v.y + v.z * v.z;
    return len != 0.0 ? v * (1.0 / sqrt(len)) : v;
}

vec4 lit() {
    // §2.14.1: a back face of a two-sided model takes the back material and −n.
    bool back = ll_two_side && gl_SecondaryColor.r < 0.5;
    vec3 n = ll_normalize(ll_normal);  // Phong: the interpolated normal, unit again
    if (back) n = -n;
    vec4 emission = back ? gl_BackMaterial.emission : gl_FrontMaterial.emission;
    vec4 ambient = back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient;
    vec4 diffuse = back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse;
    vec4 specular = back ? gl_BackMaterial.specular : gl_FrontMaterial.specular;
    float shininess = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;
    // GL_COLOR_MATERIAL: the interpolated vertex colour replaces the tracked terms.
    if (ll_color_material && (ll_color_material_face == 0x0408 || (ll_color_material_face == 0x0405) == back)) {
        if (ll_color_material_mode == 0x1600) emission = ll_color;                       // GL_EMISSION
        if (ll_color_material_mode == 0x1200 || ll_color_material_mode == 0x1602) ambient = ll_color;  // GL_AMBIENT(_AND_DIFFUSE)
        if (ll_color_material_mode == 0x1201 || ll_color_material_mode == 0x1602) diffuse = ll_color;  // GL_DIFFUSE
        if (ll_color_material_mode == 0x1202) specular = ll_color;                       // GL_SPECULAR
    }
    // Mesa: shininess 0 (on every face lit) makes the specular factor 1 where n·VP > 0.
    bool shininess_zero = gl_FrontMaterial.shininess == 0.0 && (!ll_two_side || gl_BackMaterial.shininess == 0.0);
    vec3 V = ll_eye;

    // e_cm + a_cm·a_cs    (I_surfemission + k_a·I_a)
    vec3 c0 = gl_LightModel.ambient.rgb * ambient.rgb + emission.rgb;
    vec3 c1 = vec3(0.0);
    for (int i = 0; i < 8; i++) {
        if (!ll_light[i]) continue;
        vec4 position = gl_LightSource[i].position;
        bool positional = position.w != 0.0;
        // VP_i, the unit vector from the fragment to the light (N·L's L).
        vec3 vp;
        float d2 = 0.0;
        if (positional) {
            vp = position.xyz * (1.0 / position.w) - V;
            d2 = dot(vp, vp);
            vp = vp * inversesqrt(d2);
        } else {
            vp = ll_normalize_cpu(position.xyz);
        }
        // spot_i (f_angatten) = (−VP_i·ŝ_dli)^s_rli inside the cone, else 0.
        bool has_att = false;
        float att = 1.0;
        if (gl_LightSource[i].spotCutoff != 180.0) {
            vec3 axis = ll_normalize_cpu(ll_normalize_cpu(gl_LightSource[i].spotDirection));
            float cos_angle = dot(-vp, axis);
            float inside = gl_LightSource[i].spotCosCutoff < cos_angle ? 1.0 : 0.0;
            att = inside * ll_pow(abs(cos_angle), gl_LightSource[i].spotExponent);
            has_att = true;
        }
        // att_i (f_radatten) = 1/(k_0 + k_1·d + k_2·d²), for a positional light
        // whose coefficients are not GL's default (1, 0, 0).
        float k0 = gl_LightSource[i].constantAttenuation, k1 = gl_LightSource[i].linearAttenuation,
              k2 = gl_LightSource[i].quadraticAttenuation;
        if (positional && (k0 != 1.0 || k1 != 0.0 || k2 != 0.0)) {
            float dist_y = sqrt(abs(d2));
            float dist_z = abs(d2);
            float dist_x = inversesqrt(d2) * dist_y;
            float rcp = 1.0 / ((k2 * dist_z + k1 * dist_y) + k0 * dist_x);
            att = has_att ? rcp * att : rcp;
            has_att = true;
        }
        // n·VP_i and n·ĥ_i.
        float n_dot_vp = dot(n, vp);
        float n_dot_h = n_dot_vp;
        if (!shininess_zero) {
            vec3 h;
            if (ll_local_viewer)
                h = ll_normalize(vp - ll_normalize(V));  // the eye at the origin: V points away from it
            else if (!positional)
                // normalize(VP + (0,0,1)) as Mesa makes it on the CPU. Not
                // gl_LightSource[i].halfVector: Mesa 22.3's is (0,0,0) for a
                // light left at its default position (measured: menu-lab's
                // GL_LIGHT0 lost its highlight).
                h = ll_normalize_cpu(vp + vec3(0.0, 0.0, 1.0));
            else
                h = ll_normalize(vec3(vp.x, vp.y, vp.z + 1.0));
            n_dot_h = dot(n, h);
        }
        // The diffuse factor max(n·VP, 0); the specular factor (n·ĥ)^s_rm
        // where n·VP > 0 (f_i), else 0 (with shininess 0 as Mesa makes it).
        float lit_y = max(n_dot_vp, 0.0);
        float lit_z;
        if (shininess_zero && !has_att) {
            lit_z = 0.0 < n_dot_vp ? 1.0 : 0.0;
        } else {
            float exponent = shininess_zero ? n_dot_vp : clamp(shininess, -128.0, 128.0);
            lit_z = 0.0 >= n_dot_vp ? 0.0 : ll_pow(max(n_dot_h, 0.0), exponent);
        }
        vec3 a = gl_LightSource[i].ambient.rgb * ambient.rgb;    // a_cm·a_cli  (k_a·I_la)
        vec3 d = gl_LightSource[i].diffuse.rgb * diffuse.rgb;    // d_cm·d_cli  (k_d·I_l)
        vec3 s = gl_LightSource[i].specular.rgb * specular.rgb;  // s_cm·s_cli  (k_s·I_l)
        c0 = has_att ? att * a + c0 : a + c0;
        float y = has_att ? lit_y * att : lit_y;
        float z = has_att ? lit_z * att : lit_z;
        c0 = y * d + c0;
        if (ll_separate_specular)
            c1 = z * s + c1;
        else
            c0 = z * s + c0;
    }
    // §2.14.8: each colour clamped to [0,1]; alpha is d_cm's.
    vec4 color = vec4(clamp(c0, 0.0, 1.0), clamp(diffuse.a, 0.0, 1.0));
    // §3.9 the colour sum (clamped unless fog comes next, as llvmpipe does).
    if (ll_separate_specular) {
        color.rgb = color.rgb + clamp(c1, 0.0, 1.0);
        if (!ll_fog) color.rgb = clamp(color.rgb, 0.0, 1.0);
    }
    return color;
}

void main() {
    // GL_LIGHTING off (only in a display list that turned it off: outside
    // one, lightlab draws unlit with the fixed-function pipeline): the
    // interpolated colour, as GL's own.
    vec4 color = ll_lighting ? lit() : gl_Color;
    // §3.10 fog: f from the interpolated eye distance, then C = f·C_r + (1 − f)·C_f.
    if (ll_fog) {
        float c = gl_FogFragCoord, f;
        if (ll_fog_mode == 0x2601) {  // GL_LINEAR: c·(−1/(e − s)) + e/(e − s), as Mesa's parameters
            float scale = gl_Fog.end == gl_Fog.start ? 1.0 : -1.0 / (gl_Fog.end - gl_Fog.start);
            f = c * scale + gl_Fog.end * -scale;
        } else if (ll_fog_mode == 0x0800) {  // GL_EXP
            f = exp2(-(c * ll_fog_exp_scale));
        } else {  // GL_EXP2
            float t = c * ll_fog_exp2_scale;
            f = exp2(-(t * t));
        }
        f = clamp(f, 0.0, 1.0);
        color.rgb = gl_Fog.color.rgb * (1.0 - f) + color.rgb * f;
    }
    gl_FragColor = color;
}
)";

}  // namespace ll::phong
