// --shading phong on the Mesa backends: per-pixel lighting by a GLSL
// program that evaluates GL 2.1 §2.14.1 per fragment, driven by the
// fixed-function state the program set, and the fixed-function pipeline
// wherever Phong shading does not apply (so the image there is Gouraud's,
// byte for byte).
//
// The GL 2.0 entry points the program needs (glCreateShader ... glUniform*)
// are not in the program-visible dispatch table, whose list is GL 1.0-1.3:
// a student's program must not see GL 2.0. They come from the backend's own
// loader (OSMesaGetProcAddress, eglGetProcAddress) into a table of their
// own here: load_shader_entries takes the loader the backend gave
// fill_gl_table (dispatch/dispatch.cpp), the one door to GL.
//
// Where Phong applies is the reference's rule (reference/raster.cpp,
// phong_planes: a filled triangle, GL_LIGHTING on, GL_SMOOTH): before each
// draw (glBegin, glDrawArrays/Elements/RangeElements, glRect*, glCallList(s),
// glEvalMesh2) the program is used, its uniforms set from GL's state;
// before points, lines, polygons with no face filled, glBitmap,
// glDrawPixels, glCopyPixels and glRasterPos (whose raster colour a vertex
// shader would make) the program is put away: glUseProgram(0). So unlit, GL_FLAT, points and lines are
// drawn by GL itself, as the reference draws them without Phong. GL's state
// is asked (glIsEnabled, glGet) only after a call that can change what the
// program depends on, so that consecutive draws reach Mesa as they would
// without the program.
//
// What the program does not do: texturing (the reference has no textures: a
// lit textured draw keeps the fixed-function pipeline, with a warning), a
// glMaterial per vertex between glBegin and glEnd (GLSL has no per-vertex
// material: the draw takes gl_FrontMaterial, with a warning), and GL's
// per-vertex colours on the lines or points of a draw whose other face is
// filled (glPolygonMode: the program shades them per fragment, a warning
// says so; per-vertex colours would need the lighting in the vertex shader
// too). Fog is in the fragment shader (GL_LINEAR, GL_EXP, GL_EXP2 as Mesa
// computes them), user clip planes come from gl_ClipVertex; the alpha,
// scissor, stencil and depth tests and blending follow the shader as they
// follow fixed-function fragments.
//
// Display lists: Mesa compiles glUseProgram and glUniform into a list being
// compiled, so lightlab compiles its own choices there: glUseProgram(0)
// before a list's points, lines and pixels, the program before its lit
// filled primitives, and, after the list's own glEnable/glDisable,
// glShadeModel, glLightModel, glColorMaterial, glPolygonMode and glFog, the
// uniform that follows them (glProgramUniform, GL 4.1: a list can hold it
// whatever program is in use when it runs). What a list leaves to the state
// at its glCallList is set before the call. After a glPopAttrib or a
// glCallLists inside a list lightlab cannot know the state, and GL's
// per-vertex lighting draws the rest of that list (a warning says so).
// glNewList(GL_COMPILE_AND_EXECUTE) is compiled with GL_COMPILE and called
// once at its glEndList (GL_LIST_MODE still answers GL_COMPILE_AND_EXECUTE).
//
// How close it comes to the reference (tests/test_conformance.cpp, phong):
// on llvmpipe, bit for bit on every program of the test suite but three
// pixels of polyhedra and of clip-plane, 1 LSB each (a sum within an ulp of
// a half-integer, as the fixed-function path has at one pixel of
// polyhedra), and the two departures above (display-lists' per-vertex
// glMaterial, polygon-offset-modes' lines of half-filled draws). That is
// because the reference copies llvmpipe's arithmetic and the shader does
// the reference's operations, in its order: pow as exp2(log2(x)·y) with gallivm's
// polynomials on both sides, RSQ as 1/sqrt, DP3 summed last to first, the
// normalisations Mesa does on the CPU (the light's direction and half
// vector) done the same way here, and llvmpipe interpolates the position,
// normal and colour varyings through the same float plane equations,
// perspective-correct through 1/w, that the reference's PhongPlanes build.
// On softpipe the differences are its own rasterizer's, as without Phong
// (edge pixels, per-quad interpolation: 1 LSB), and its own exp2 and log2.

#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "phong.h"
#include "reference/pipeline.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <array>
#include <map>
#include <sstream>
#include <vector>

namespace ll {

namespace {

// ---------------------------------------------------------------- GL 2.0
// The shader entry points, from the backend's loader; nullptr where it has none.
struct ShaderTable {
    PFNGLCREATESHADERPROC CreateShader = nullptr;
    PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
    PFNGLCOMPILESHADERPROC CompileShader = nullptr;
    PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
    PFNGLDELETESHADERPROC DeleteShader = nullptr;
    PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
    PFNGLATTACHSHADERPROC AttachShader = nullptr;
    PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
    PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
    PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
    PFNGLUSEPROGRAMPROC UseProgram = nullptr;
    PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = nullptr;
    PFNGLUNIFORM1IPROC Uniform1i = nullptr;
    PFNGLUNIFORM1FPROC Uniform1f = nullptr;
    // GL 4.1 (ARB_separate_shader_objects): a uniform set without the
    // program in use, which a display list can hold. Optional.
    PFNGLPROGRAMUNIFORM1IPROC ProgramUniform1i = nullptr;
    PFNGLPROGRAMUNIFORM1FPROC ProgramUniform1f = nullptr;
};
ShaderTable g_sh;
std::string g_loaded_from;  // the backend that filled g_sh

// ---------------------------------------------------------------- the GLSL program
// The vertex half: gl_Position as the fixed-function pipeline makes it
// (Mesa's own modelview-projection, formed on the CPU, times the vertex, in
// the same order of multiply-adds), so the same pixels are covered; the
// eye-space position and normal (§2.11.3: n_e = n·M⁻¹, each component a dot
// product with a column of M⁻¹, as the reference's DP3) go to the fragments.
// It lights in eye coordinates always, where Mesa's fixed function (and the
// reference) light in object coordinates when nothing needs eye ones: the
// same equation, other roundings, which changed no pixel of the test suite.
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

// ---------------------------------------------------------------- the state the program depends on
// Each piece of GL state the shader's ll_ uniforms hold, or that decides
// between the program and the fixed-function pipeline, by one number.
enum Item {
    kLight0 = 0,  // .. kLight0 + 7: glEnable(GL_LIGHTi)
    kLighting = 8, kLocalViewer, kTwoSide, kSeparateSpecular, kColorMaterial, kColorMaterialFace,
    kColorMaterialMode, kNormalize, kRescaleNormal, kFog, kFogMode, kFogExpScale, kFogExp2Scale,
    kUniformItems,  // the items above are uniforms; those below decide the program only
    kSmooth = kUniformItems, kFrontFill, kBackFill, kTexture1D, kTexture2D, kTexture3D, kTextureCube,
    kItems
};
const char *const kUniformNames[kUniformItems] = {
    "ll_light[0]", "ll_light[1]", "ll_light[2]", "ll_light[3]", "ll_light[4]", "ll_light[5]", "ll_light[6]",
    "ll_light[7]", "ll_lighting", "ll_local_viewer", "ll_two_side", "ll_separate_specular", "ll_color_material",
    "ll_color_material_face", "ll_color_material_mode", "ll_normalize", "ll_rescale_normal", "ll_fog",
    "ll_fog_mode", "ll_fog_exp_scale", "ll_fog_exp2_scale"};
bool float_item(int i) { return i == kFogExpScale || i == kFogExp2Scale; }

using State = std::array<float, kItems>;

// Phong applies (reference/raster.cpp phong_planes): lit, smooth, a face
// filled; and lightlab's program does not texture.
bool phong_applies(const State &s) {
    return s[kLighting] != 0 && s[kSmooth] != 0 && (s[kFrontFill] != 0 || s[kBackFill] != 0) && s[kTexture1D] == 0 &&
           s[kTexture2D] == 0 && s[kTexture3D] == 0 && s[kTextureCube] == 0;
    // One face filled is enough: the program shades the filled faces as the
    // reference does, and the other face's lines or points per fragment
    // too, where the reference lights them per vertex (refresh warns); GL
    // itself would draw the filled faces by Gouraud, a far larger difference.
}

// GL_EXP and GL_EXP2's factor 2^−(c·scale) and 2^−(c·scale)²: the density
// over ln 2 or √ln 2, in double, as Mesa's fog parameters (the reference's fog_of).
void fog_scales(float density, float *exp_scale, float *exp2_scale) {
    constexpr double kLog2E = 1.4426950408889634074, kOneOverSqrtLn2 = 1.201122408786449815;
    *exp_scale = static_cast<float>(density * kLog2E);
    *exp2_scale = static_cast<float>(density * kOneOverSqrtLn2);
}

// What a display list does, as its glNewList ... glEndList showed it.
enum class Binding { Entry, Program, Fixed };  // the program in use: the caller's, ours, none
struct ListInfo {
    std::map<int, float> exit_known;  // the items it sets, and to what, at its end
    bool exit_indeterminate = false;  // after it, lightlab cannot know the items (glPopAttrib, ...)
    Binding exit_binding = Binding::Entry;
    bool entry_draws = false;  // filled draws that take the caller's program (decided at the glCallList)
    bool risky = false;        // filled draws ours, unless the caller's state was lit and flat, unfilled or textured
    bool touches = false;      // it calls glUseProgram or glProgramUniform
};

// A list being compiled: what its commands so far set.
struct Compiling {
    GLuint list = 0;
    bool execute = false;  // glNewList(GL_COMPILE_AND_EXECUTE), compiled as GL_COMPILE
    std::map<int, float> known;
    bool indeterminate = false;
    Binding binding = Binding::Entry;
    bool decided = false;  // a decision item was set in the list (its draws no longer take the caller's)
    ListInfo info;
};

struct Phong {
    bool on = false;
    GLuint program = 0;
    GLint loc[kUniformItems] = {};
    GlTable saved{};          // the backend's own entries, which the wrappers call
    GLuint current = ~0u;     // the program in use (0: fixed function; ~0: not known)
    bool dirty = true;        // a call may have changed the state: ask GL again at the next draw
    State state{};            // the state, as last asked
    State uploaded{};         // what the program's uniforms hold
    bool uploaded_valid = false;
    bool in_begin = false;    // between a glBegin GL took and its glEnd
    Compiling compiling;      // .list 0: no list being compiled
    std::map<GLuint, ListInfo> lists;
    bool said_texture = false, said_mixed = false, said_risky = false, said_indeterminate = false,
         said_material = false;
};
Phong &ph() {
    static Phong &p = *new Phong;  // never destroyed: a program may exit() anywhere
    return p;
}

// ---- building the program

// GLSL's info log as one sentence: its lines joined by "; ".
std::string one_line(const std::string &log) {
    std::string out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
        const size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos) continue;
        out += (out.empty() ? "" : "; ") + line.substr(start);
    }
    return out.empty() ? "(no info log)" : out;
}

GLuint compile(GLenum kind, const std::string &source, const std::string &what) {
    const GLuint s = g_sh.CreateShader(kind);
    if (!s) throw Error(kRuntimeFailure, "--shading phong: glCreateShader failed for the " + what);
    const GLchar *text = source.c_str();
    g_sh.ShaderSource(s, 1, &text, nullptr);
    g_sh.CompileShader(s);
    GLint ok = 0, length = 0;
    g_sh.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        g_sh.GetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        g_sh.GetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, &log[0]);
        log.resize(std::strlen(log.c_str()));
        throw Error(kRuntimeFailure, "--shading phong: the " + what + " does not compile: " + one_line(log));
    }
    return s;
}

std::string read_file(const char *path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(kRuntimeFailure, std::string("LIGHTLAB_PHONG_FRAGMENT_SHADER=") + path +
                                         ": cannot read it (unset it for lightlab's own fragment shader)");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// ---- asking GL for the state (outside glBegin/glEnd and display lists)

bool enabled(GLenum cap) { return ph().saved.IsEnabled(cap) == GL_TRUE; }
GLint integer(GLenum pname) {
    GLint v[4] = {0, 0, 0, 0};
    ph().saved.GetIntegerv(pname, v);
    return v[0];
}

State ask_gl() {
    State s{};
    for (int i = 0; i < 8; i++) s[kLight0 + i] = enabled(GL_LIGHT0 + i);
    s[kLighting] = enabled(GL_LIGHTING);
    s[kLocalViewer] = integer(GL_LIGHT_MODEL_LOCAL_VIEWER) != 0;
    s[kTwoSide] = integer(GL_LIGHT_MODEL_TWO_SIDE) != 0;
    s[kSeparateSpecular] = integer(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SEPARATE_SPECULAR_COLOR;
    s[kColorMaterial] = enabled(GL_COLOR_MATERIAL);
    s[kColorMaterialFace] = static_cast<float>(integer(GL_COLOR_MATERIAL_FACE));
    s[kColorMaterialMode] = static_cast<float>(integer(GL_COLOR_MATERIAL_PARAMETER));
    s[kNormalize] = enabled(GL_NORMALIZE);
    s[kRescaleNormal] = enabled(GL_RESCALE_NORMAL);
    s[kFog] = enabled(GL_FOG);
    s[kFogMode] = static_cast<float>(integer(GL_FOG_MODE));
    GLfloat density = 0;
    ph().saved.GetFloatv(GL_FOG_DENSITY, &density);
    fog_scales(density, &s[kFogExpScale], &s[kFogExp2Scale]);
    s[kSmooth] = integer(GL_SHADE_MODEL) == GL_SMOOTH;
    GLint modes[2] = {GL_FILL, GL_FILL};
    ph().saved.GetIntegerv(GL_POLYGON_MODE, modes);
    s[kFrontFill] = modes[0] == GL_FILL;
    s[kBackFill] = modes[1] == GL_FILL;
    s[kTexture1D] = enabled(GL_TEXTURE_1D);
    s[kTexture2D] = enabled(GL_TEXTURE_2D);
    s[kTexture3D] = enabled(GL_TEXTURE_3D);
    s[kTextureCube] = enabled(GL_TEXTURE_CUBE_MAP);
    return s;
}

void use(GLuint program) {
    Phong &p = ph();
    if (p.current == program) return;
    g_sh.UseProgram(program);
    p.current = program;
}

void set_uniform(int item, float v, bool direct) {
    const Phong &p = ph();
    const GLint at = p.loc[item];
    if (direct && float_item(item))
        g_sh.ProgramUniform1f(p.program, at, v);
    else if (direct)
        g_sh.ProgramUniform1i(p.program, at, static_cast<GLint>(v));
    else if (float_item(item))
        g_sh.Uniform1f(at, v);
    else
        g_sh.Uniform1i(at, static_cast<GLint>(v));
}

// The state now, asked of GL after a call that may have changed it; the
// program's uniforms set from it when Phong applies, or when a display list
// about to run may use the program (`lists`).
void refresh(bool lists = false) {
    Phong &p = ph();
    if (p.dirty) {
        p.dirty = false;
        p.state = ask_gl();
        const State &s = p.state;
        const bool textured = s[kTexture1D] != 0 || s[kTexture2D] != 0 || s[kTexture3D] != 0 || s[kTextureCube] != 0;
        if (s[kLighting] != 0 && s[kSmooth] != 0 && textured && !p.said_texture) {
            p.said_texture = true;
            warning("--shading phong: a lit draw with texturing on: lightlab's GLSL program does not texture, so "
                    "GL's per-vertex lighting (Gouraud) draws it");
        }
        if (s[kLighting] != 0 && s[kSmooth] != 0 && !textured && s[kFrontFill] != s[kBackFill] && !p.said_mixed) {
            p.said_mixed = true;
            warning("--shading phong: a lit draw with one face filled and the other not (glPolygonMode): "
                    "lightlab's program shades the filled faces per pixel, as the reference does, and the other "
                    "face's lines or points per fragment too, where the reference lights them per vertex");
        }
    }
    if (!(lists || phong_applies(p.state)) || (p.uploaded_valid && p.uploaded == p.state)) return;
    const bool direct = g_sh.ProgramUniform1i && g_sh.ProgramUniform1f;  // no need to use the program
    if (!direct) use(p.program);
    for (int i = 0; i < kUniformItems; i++)
        if (!p.uploaded_valid || p.uploaded[i] != p.state[i]) set_uniform(i, p.state[i], direct);
    p.uploaded = p.state;
    p.uploaded_valid = true;
}

// ---- display lists being compiled

bool compiling() { return ph().compiling.list != 0; }

// Compiled into the list: the program (or none) for what follows.
void compile_binding(Binding b) {
    Compiling &c = ph().compiling;
    if (c.binding == b) return;
    g_sh.UseProgram(b == Binding::Program ? ph().program : 0);
    c.binding = b;
    c.info.touches = true;
}

bool is_decision(int item) { return item == kLighting || item >= kUniformItems; }

// A filled draw in the list: the program, or none, from what the list set
// and, for the rest, from the caller's state (decided at its glCallList).
void compile_filled_draw() {
    Compiling &c = ph().compiling;
    if (c.indeterminate) return compile_binding(Binding::Fixed);  // lightlab can't know the state here
    auto known = [&](int item, float *v) {
        auto it = c.known.find(item);
        if (it == c.known.end()) return false;
        *v = it->second;
        return true;
    };
    // Each part of phong_applies: known false rules Phong out (the list
    // itself does), unknown leaves it to the caller's state.
    bool all_known = true, only_lighting_unknown = true;
    auto part = [&](int item, bool wanted) {
        float v = 0;
        if (!known(item, &v)) {
            all_known = false;
            if (item != kLighting) only_lighting_unknown = false;
            return true;
        }
        return (v != 0) == wanted;
    };
    bool possible = part(kLighting, true) && part(kSmooth, true);
    for (int t : {kTexture1D, kTexture2D, kTexture3D, kTextureCube}) possible = part(t, false) && possible;
    float front = 0, back = 0;
    const bool front_known = known(kFrontFill, &front), back_known = known(kBackFill, &back);
    if (front_known && back_known && front == 0 && back == 0) possible = false;  // both faces lines or points
    if (!((front_known && front != 0) || (back_known && back != 0) || (front_known && back_known))) {
        all_known = false;  // whether a face is filled is the caller's
        only_lighting_unknown = false;
    }
    if (!possible) return compile_binding(Binding::Fixed);
    if (all_known) return compile_binding(Binding::Program);
    // Part of the decision is the caller's. Unchanged so far in the list,
    // the caller's binding is right; else ours, which draws unlit too.
    if (c.binding == Binding::Entry && !c.decided) {
        c.info.entry_draws = true;
        return;
    }
    if (!only_lighting_unknown) c.info.risky = true;
    compile_binding(Binding::Program);
}

// A state call compiled into the list: `item` is now `v` when the list runs.
void compile_set(int item, float v) {
    Phong &p = ph();
    Compiling &c = p.compiling;
    c.known[item] = v;
    if (is_decision(item)) c.decided = true;
    if (item >= kUniformItems) return;
    if (!g_sh.ProgramUniform1i || !g_sh.ProgramUniform1f) {
        c.indeterminate = true;  // no glProgramUniform (GL 4.1): the uniform cannot follow inside a list
        return;
    }
    if (float_item(item))
        g_sh.ProgramUniform1f(p.program, p.loc[item], v);
    else
        g_sh.ProgramUniform1i(p.program, p.loc[item], static_cast<GLint>(v));
    c.info.touches = true;
}

void say_indeterminate(const char *why) {
    Phong &p = ph();
    if (p.said_indeterminate) return;
    p.said_indeterminate = true;
    warning(std::string("--shading phong: display list ") + std::to_string(p.compiling.list) + ": after " + why +
            " inside it lightlab cannot follow the lighting state, so GL's per-vertex lighting (Gouraud) draws "
            "the rest of the list");
}

// ---- what the wrapped entries do before (or after) the backend's

bool filled_mode(GLenum mode) { return mode >= GL_TRIANGLES && mode <= GL_POLYGON; }

// Before a draw of filled primitives (true) or of anything else (false).
void before_draw(bool filled) {
    Phong &p = ph();
    if (p.in_begin) return;  // GL refuses the draw; nothing to set (a query there is an error too)
    if (compiling()) {
        if (filled)
            compile_filled_draw();
        else
            compile_binding(Binding::Fixed);
        return;
    }
    if (!filled) return use(0);
    refresh();
    use(phong_applies(p.state) ? p.program : 0);
}

// After a state call: outside a list GL is asked again at the next draw;
// in one, `item` (when the call was valid: `valid`) takes `v` there.
void state_set(int item, float v, bool valid = true) {
    Phong &p = ph();
    if (p.in_begin) return;  // GL_INVALID_OPERATION: nothing changed
    if (!compiling()) {
        p.dirty = true;
        return;
    }
    if (valid) compile_set(item, v);
}

void after_lists(const std::vector<GLuint> &names);

// Before glCallList(s) of `names`.
void before_lists(const std::vector<GLuint> &names) {
    Phong &p = ph();
    if (p.in_begin) return;
    if (compiling()) {
        // The lists' draws that take the caller's program take ours here.
        bool entry = false;
        for (GLuint n : names) {
            auto it = p.lists.find(n);
            entry = entry || it == p.lists.end() || it->second.entry_draws;
        }
        if (entry) compile_filled_draw();
        return;
    }
    bool touches = false;
    for (GLuint n : names) {
        auto it = p.lists.find(n);
        touches = touches || (it != p.lists.end() && it->second.touches);
    }
    refresh(touches);
    const bool phong = phong_applies(p.state);
    use(phong ? p.program : 0);
    if (phong || p.said_risky) return;
    const State &s = p.state;
    for (GLuint n : names) {
        auto it = p.lists.find(n);
        if (it == p.lists.end() || !it->second.risky || s[kLighting] == 0) continue;
        p.said_risky = true;
        warning("--shading phong: display list " + std::to_string(n) +
                " switches between lines or points and lit filled primitives while GL_FLAT, an unfilled "
                "glPolygonMode or texturing is on from before it: its filled primitives after the switch are "
                "shaded per pixel");
        break;
    }
}

// After glCallList(s) of `names` (which GL ran, or compiled).
void after_lists(const std::vector<GLuint> &names) {
    Phong &p = ph();
    if (p.in_begin) return;
    if (compiling()) {
        Compiling &c = p.compiling;
        for (GLuint n : names) {
            auto it = p.lists.find(n);
            if (it == p.lists.end()) {  // not made yet, or not by a program lightlab watched: anything
                c.indeterminate = true;
                continue;
            }
            const ListInfo &l = it->second;
            for (const auto &kv : l.exit_known) {
                c.known[kv.first] = kv.second;
                if (is_decision(kv.first)) c.decided = true;
            }
            c.indeterminate = c.indeterminate || l.exit_indeterminate;
            if (l.exit_binding != Binding::Entry) c.binding = l.exit_binding;
            c.info.risky = c.info.risky || l.risky;
            c.info.touches = c.info.touches || l.touches;
        }
        if (c.indeterminate) say_indeterminate("a glCallList of a list lightlab did not see made");
        return;
    }
    for (GLuint n : names) {
        auto it = p.lists.find(n);
        if (it == p.lists.end()) continue;
        const ListInfo &l = it->second;
        if (!l.exit_known.empty() || l.exit_indeterminate) p.dirty = true;
        if (l.touches) {  // the list's own glUseProgram and uniforms: set ours again before the next draw
            p.current = ~0u;
            p.uploaded_valid = false;
        }
    }
}

// glCallLists' names: GL 2.1 §5.4 (the reference's reading), each offset by
// glListBase.
std::vector<GLuint> list_names(GLsizei n, GLenum type, const void *lists) {
    std::vector<GLuint> out = ref::call_lists_names(n, type, lists);
    const GLuint base = static_cast<GLuint>(integer(GL_LIST_BASE));
    for (GLuint &name : out) name += base;
    return out;
}

// ---- the wrappers: one per entry that matters, each calling the backend's.

#define LL_SAVED ph().saved

void APIENTRY wrap_Begin(GLenum mode) {
    Phong &p = ph();
    const bool was_in = p.in_begin;
    before_draw(filled_mode(mode));
    LL_SAVED.Begin(mode);
    if (!was_in && mode <= GL_POLYGON) p.in_begin = true;
}
void APIENTRY wrap_End() {
    LL_SAVED.End();
    ph().in_begin = false;
}
void APIENTRY wrap_DrawArrays(GLenum mode, GLint first, GLsizei count) {
    before_draw(filled_mode(mode));
    LL_SAVED.DrawArrays(mode, first, count);
}
void APIENTRY wrap_DrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices) {
    before_draw(filled_mode(mode));
    LL_SAVED.DrawElements(mode, count, type, indices);
}
void APIENTRY wrap_DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                     const void *indices) {
    before_draw(filled_mode(mode));
    LL_SAVED.DrawRangeElements(mode, start, end, count, type, indices);
}
void APIENTRY wrap_EvalMesh1(GLenum mode, GLint i1, GLint i2) {
    before_draw(false);
    LL_SAVED.EvalMesh1(mode, i1, i2);
}
void APIENTRY wrap_EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
    before_draw(mode == GL_FILL);
    LL_SAVED.EvalMesh2(mode, i1, i2, j1, j2);
}
void APIENTRY wrap_Bitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym, const GLubyte *b) {
    before_draw(false);
    LL_SAVED.Bitmap(w, h, xo, yo, xm, ym, b);
}
void APIENTRY wrap_DrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void *pixels) {
    before_draw(false);
    LL_SAVED.DrawPixels(w, h, format, type, pixels);
}
void APIENTRY wrap_CopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
    before_draw(false);
    LL_SAVED.CopyPixels(x, y, w, h, type);
}
#define LL_RECT(suffix, params, args) \
    void APIENTRY wrap_Rect##suffix params { before_draw(true); LL_SAVED.Rect##suffix args; }
LL_RECT(d, (GLdouble a, GLdouble b, GLdouble c, GLdouble d), (a, b, c, d))
LL_RECT(f, (GLfloat a, GLfloat b, GLfloat c, GLfloat d), (a, b, c, d))
LL_RECT(i, (GLint a, GLint b, GLint c, GLint d), (a, b, c, d))
LL_RECT(s, (GLshort a, GLshort b, GLshort c, GLshort d), (a, b, c, d))
LL_RECT(dv, (const GLdouble *a, const GLdouble *b), (a, b))
LL_RECT(fv, (const GLfloat *a, const GLfloat *b), (a, b))
LL_RECT(iv, (const GLint *a, const GLint *b), (a, b))
LL_RECT(sv, (const GLshort *a, const GLshort *b), (a, b))
#undef LL_RECT
// glRasterPos: with a vertex shader in use, the shader would make the raster
// position's colour (GL 2.0 §2.13); GL's per-vertex lighting makes it here.
#define LL_RASTER_POS(suffix, params, args) \
    void APIENTRY wrap_RasterPos##suffix params { before_draw(false); LL_SAVED.RasterPos##suffix args; }
LL_RASTER_POS(2d, (GLdouble x, GLdouble y), (x, y))
LL_RASTER_POS(2f, (GLfloat x, GLfloat y), (x, y))
LL_RASTER_POS(2i, (GLint x, GLint y), (x, y))
LL_RASTER_POS(2s, (GLshort x, GLshort y), (x, y))
LL_RASTER_POS(3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
LL_RASTER_POS(3f, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
LL_RASTER_POS(3i, (GLint x, GLint y, GLint z), (x, y, z))
LL_RASTER_POS(3s, (GLshort x, GLshort y, GLshort z), (x, y, z))
LL_RASTER_POS(4d, (GLdouble x, GLdouble y, GLdouble z, GLdouble w), (x, y, z, w))
LL_RASTER_POS(4f, (GLfloat x, GLfloat y, GLfloat z, GLfloat w), (x, y, z, w))
LL_RASTER_POS(4i, (GLint x, GLint y, GLint z, GLint w), (x, y, z, w))
LL_RASTER_POS(4s, (GLshort x, GLshort y, GLshort z, GLshort w), (x, y, z, w))
LL_RASTER_POS(2dv, (const GLdouble *v), (v))
LL_RASTER_POS(2fv, (const GLfloat *v), (v))
LL_RASTER_POS(2iv, (const GLint *v), (v))
LL_RASTER_POS(2sv, (const GLshort *v), (v))
LL_RASTER_POS(3dv, (const GLdouble *v), (v))
LL_RASTER_POS(3fv, (const GLfloat *v), (v))
LL_RASTER_POS(3iv, (const GLint *v), (v))
LL_RASTER_POS(3sv, (const GLshort *v), (v))
LL_RASTER_POS(4dv, (const GLdouble *v), (v))
LL_RASTER_POS(4fv, (const GLfloat *v), (v))
LL_RASTER_POS(4iv, (const GLint *v), (v))
LL_RASTER_POS(4sv, (const GLshort *v), (v))
#undef LL_RASTER_POS

void APIENTRY wrap_CallList(GLuint list) {
    before_lists({list});
    LL_SAVED.CallList(list);
    after_lists({list});
}
void APIENTRY wrap_CallLists(GLsizei n, GLenum type, const void *lists) {
    Phong &p = ph();
    if (compiling() && !p.in_begin) {
        // Its names depend on glListBase when the list runs.
        compile_filled_draw();
        LL_SAVED.CallLists(n, type, lists);
        p.compiling.indeterminate = true;
        say_indeterminate("a glCallLists");
        return;
    }
    const std::vector<GLuint> names = p.in_begin ? std::vector<GLuint>() : list_names(n, type, lists);
    before_lists(names);
    LL_SAVED.CallLists(n, type, lists);
    after_lists(names);
}
void APIENTRY wrap_NewList(GLuint list, GLenum mode) {
    Phong &p = ph();
    const bool could = !compiling() && !p.in_begin;
    LL_SAVED.NewList(list, mode == GL_COMPILE_AND_EXECUTE ? GL_COMPILE : mode);
    if (!could) return;  // GL_INVALID_OPERATION: nothing changed
    const GLuint now = static_cast<GLuint>(integer(GL_LIST_INDEX));
    if (now == 0) return;  // GL refused it (list 0, a bad mode)
    p.compiling = Compiling();
    p.compiling.list = now;
    p.compiling.execute = mode == GL_COMPILE_AND_EXECUTE;
}
void APIENTRY wrap_EndList() {
    Phong &p = ph();
    LL_SAVED.EndList();
    if (!compiling() || p.in_begin) return;
    Compiling c = p.compiling;
    p.compiling = Compiling();
    c.info.exit_known = c.known;
    c.info.exit_indeterminate = c.indeterminate;
    c.info.exit_binding = c.binding;
    p.lists[c.list] = c.info;
    if (c.execute) wrap_CallList(c.list);  // GL_COMPILE_AND_EXECUTE: now run
}
void APIENTRY wrap_DeleteLists(GLuint list, GLsizei range) {
    LL_SAVED.DeleteLists(list, range);
    Phong &p = ph();
    if (p.in_begin || range < 0) return;
    for (GLsizei i = 0; i < range; i++) p.lists.erase(list + static_cast<GLuint>(i));
}
// glNewList(GL_COMPILE_AND_EXECUTE) is compiled as GL_COMPILE: GL_LIST_MODE
// still says what the program asked for.
#define LL_GET(suffix, type)                                                        \
    void APIENTRY wrap_Get##suffix(GLenum pname, type *v) {                         \
        LL_SAVED.Get##suffix(pname, v);                                             \
        if (pname == GL_LIST_MODE && v && compiling() && ph().compiling.execute)    \
            *v = static_cast<type>(GL_COMPILE_AND_EXECUTE);                         \
    }
LL_GET(Integerv, GLint)
LL_GET(Floatv, GLfloat)
LL_GET(Doublev, GLdouble)
#undef LL_GET

int cap_item(GLenum cap) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + 8) return kLight0 + static_cast<int>(cap - GL_LIGHT0);
    switch (cap) {
        case GL_LIGHTING: return kLighting;
        case GL_COLOR_MATERIAL: return kColorMaterial;
        case GL_NORMALIZE: return kNormalize;
        case GL_RESCALE_NORMAL: return kRescaleNormal;
        case GL_FOG: return kFog;
        case GL_TEXTURE_1D: return kTexture1D;
        case GL_TEXTURE_2D: return kTexture2D;
        case GL_TEXTURE_3D: return kTexture3D;
        case GL_TEXTURE_CUBE_MAP: return kTextureCube;
        default: return -1;
    }
}
void APIENTRY wrap_Enable(GLenum cap) {
    LL_SAVED.Enable(cap);
    if (cap_item(cap) >= 0) state_set(cap_item(cap), 1);
}
void APIENTRY wrap_Disable(GLenum cap) {
    LL_SAVED.Disable(cap);
    if (cap_item(cap) >= 0) state_set(cap_item(cap), 0);
}
void APIENTRY wrap_ShadeModel(GLenum mode) {
    LL_SAVED.ShadeModel(mode);
    state_set(kSmooth, mode == GL_SMOOTH, mode == GL_SMOOTH || mode == GL_FLAT);
}
void APIENTRY wrap_PolygonMode(GLenum face, GLenum mode) {
    LL_SAVED.PolygonMode(face, mode);
    const bool valid = mode == GL_POINT || mode == GL_LINE || mode == GL_FILL;
    if (face == GL_FRONT || face == GL_FRONT_AND_BACK) state_set(kFrontFill, mode == GL_FILL, valid);
    if (face == GL_BACK || face == GL_FRONT_AND_BACK) state_set(kBackFill, mode == GL_FILL, valid);
}
void APIENTRY wrap_ColorMaterial(GLenum face, GLenum mode) {
    LL_SAVED.ColorMaterial(face, mode);
    const bool valid = (face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK) &&
                       (mode == GL_EMISSION || mode == GL_AMBIENT || mode == GL_DIFFUSE || mode == GL_SPECULAR ||
                        mode == GL_AMBIENT_AND_DIFFUSE);
    state_set(kColorMaterialFace, static_cast<float>(face), valid);
    state_set(kColorMaterialMode, static_cast<float>(mode), valid);
}
void APIENTRY wrap_PopAttrib() {
    LL_SAVED.PopAttrib();
    Phong &p = ph();
    if (p.in_begin) return;
    if (!compiling()) {
        p.dirty = true;
    } else {
        p.compiling.indeterminate = true;  // what it restores depends on the caller's glPushAttrib
        say_indeterminate("a glPopAttrib");
    }
}
// glLightModel: the global ambient is gl_LightModel.ambient, which the
// shader reads at each draw; the other three are uniforms of lightlab's.
void light_model(GLenum pname, float v) {
    if (pname == GL_LIGHT_MODEL_LOCAL_VIEWER) state_set(kLocalViewer, v != 0);
    if (pname == GL_LIGHT_MODEL_TWO_SIDE) state_set(kTwoSide, v != 0);
    if (pname == GL_LIGHT_MODEL_COLOR_CONTROL) {
        const GLenum e = static_cast<GLenum>(v);
        state_set(kSeparateSpecular, e == GL_SEPARATE_SPECULAR_COLOR,
                  e == GL_SEPARATE_SPECULAR_COLOR || e == GL_SINGLE_COLOR);
    }
}
void APIENTRY wrap_LightModelf(GLenum pname, GLfloat v) { LL_SAVED.LightModelf(pname, v); light_model(pname, v); }
void APIENTRY wrap_LightModeli(GLenum pname, GLint v) {
    LL_SAVED.LightModeli(pname, v);
    light_model(pname, static_cast<float>(v));
}
void APIENTRY wrap_LightModelfv(GLenum pname, const GLfloat *v) {
    LL_SAVED.LightModelfv(pname, v);
    if (v) light_model(pname, v[0]);
}
void APIENTRY wrap_LightModeliv(GLenum pname, const GLint *v) {
    LL_SAVED.LightModeliv(pname, v);
    if (v) light_model(pname, static_cast<float>(v[0]));
}
// glFog: its colour, start and end are gl_Fog's; the mode and the density's
// scales are uniforms of lightlab's.
void fog(GLenum pname, float v) {
    if (pname == GL_FOG_MODE) {
        const GLenum e = static_cast<GLenum>(v);
        state_set(kFogMode, static_cast<float>(e), e == GL_LINEAR || e == GL_EXP || e == GL_EXP2);
    } else if (pname == GL_FOG_DENSITY) {
        float e = 0, e2 = 0;
        fog_scales(v, &e, &e2);
        state_set(kFogExpScale, e, v >= 0);
        state_set(kFogExp2Scale, e2, v >= 0);
    }
}
void APIENTRY wrap_Fogf(GLenum pname, GLfloat v) { LL_SAVED.Fogf(pname, v); fog(pname, v); }
void APIENTRY wrap_Fogi(GLenum pname, GLint v) { LL_SAVED.Fogi(pname, v); fog(pname, static_cast<float>(v)); }
void APIENTRY wrap_Fogfv(GLenum pname, const GLfloat *v) {
    LL_SAVED.Fogfv(pname, v);
    if (v) fog(pname, v[0]);
}
void APIENTRY wrap_Fogiv(GLenum pname, const GLint *v) {
    LL_SAVED.Fogiv(pname, v);
    if (v) fog(pname, static_cast<float>(v[0]));
}
// glMaterial between glBegin and glEnd makes a material per vertex, which
// GLSL cannot read: the program lights the draw with gl_FrontMaterial.
void material_in_begin() {
    Phong &p = ph();
    if (!p.in_begin || p.said_material) return;
    p.said_material = true;
    warning("--shading phong: glMaterial between glBegin and glEnd: GLSL has no per-vertex material, so "
            "lightlab's program lights the whole primitive with the material GL holds at the draw, and the "
            "reference with the one it holds when it rasterizes");
}
#define LL_MATERIAL(suffix, type)                                                   \
    void APIENTRY wrap_Material##suffix(GLenum face, GLenum pname, type param) {    \
        LL_SAVED.Material##suffix(face, pname, param);                              \
        material_in_begin();                                                        \
    }
LL_MATERIAL(f, GLfloat)
LL_MATERIAL(i, GLint)
LL_MATERIAL(fv, const GLfloat *)
LL_MATERIAL(iv, const GLint *)
#undef LL_MATERIAL
#undef LL_SAVED

}  // namespace

void load_shader_entries(const std::string &backend, const std::function<void *(const char *)> &loader) {
    g_loaded_from = backend;
#define LL_SH(name, type) g_sh.name = reinterpret_cast<type>(loader("gl" #name))
    LL_SH(CreateShader, PFNGLCREATESHADERPROC);
    LL_SH(ShaderSource, PFNGLSHADERSOURCEPROC);
    LL_SH(CompileShader, PFNGLCOMPILESHADERPROC);
    LL_SH(GetShaderiv, PFNGLGETSHADERIVPROC);
    LL_SH(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC);
    LL_SH(DeleteShader, PFNGLDELETESHADERPROC);
    LL_SH(CreateProgram, PFNGLCREATEPROGRAMPROC);
    LL_SH(AttachShader, PFNGLATTACHSHADERPROC);
    LL_SH(LinkProgram, PFNGLLINKPROGRAMPROC);
    LL_SH(GetProgramiv, PFNGLGETPROGRAMIVPROC);
    LL_SH(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC);
    LL_SH(UseProgram, PFNGLUSEPROGRAMPROC);
    LL_SH(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC);
    LL_SH(Uniform1i, PFNGLUNIFORM1IPROC);
    LL_SH(Uniform1f, PFNGLUNIFORM1FPROC);
    LL_SH(ProgramUniform1i, PFNGLPROGRAMUNIFORM1IPROC);
    LL_SH(ProgramUniform1f, PFNGLPROGRAMUNIFORM1FPROC);
#undef LL_SH
}

void start_phong_shading(const std::string &backend) {
    Phong &p = ph();
    if (p.on) return;
    // Every entry, and a GL of 2.0 or later (a loader may hand out entries
    // the context cannot run).
    const void *const entries[] = {
        reinterpret_cast<void *>(g_sh.CreateShader),     reinterpret_cast<void *>(g_sh.ShaderSource),
        reinterpret_cast<void *>(g_sh.CompileShader),    reinterpret_cast<void *>(g_sh.GetShaderiv),
        reinterpret_cast<void *>(g_sh.GetShaderInfoLog), reinterpret_cast<void *>(g_sh.DeleteShader),
        reinterpret_cast<void *>(g_sh.CreateProgram),    reinterpret_cast<void *>(g_sh.AttachShader),
        reinterpret_cast<void *>(g_sh.LinkProgram),      reinterpret_cast<void *>(g_sh.GetProgramiv),
        reinterpret_cast<void *>(g_sh.GetProgramInfoLog), reinterpret_cast<void *>(g_sh.UseProgram),
        reinterpret_cast<void *>(g_sh.GetUniformLocation), reinterpret_cast<void *>(g_sh.Uniform1i),
        reinterpret_cast<void *>(g_sh.Uniform1f)};
    bool all = g_loaded_from == backend;
    for (const void *e : entries) all = all && e != nullptr;
    const GLubyte *version = gl.GetString(GL_VERSION);
    const int major = version ? std::atoi(reinterpret_cast<const char *>(version)) : 0;
    if (!all || major < 2)
        throw Error(kRuntimeFailure, "--shading phong: the " + backend + " backend's GL (" +
                                         (version ? reinterpret_cast<const char *>(version) : "no version") +
                                         ") has no GLSL (GL 2.0), which per-pixel shading needs there (try "
                                         "--backend reference)");
    const char *custom = std::getenv("LIGHTLAB_PHONG_FRAGMENT_SHADER");
    const std::string fragment = custom && *custom ? read_file(custom) : kFragmentShader;
    const std::string fragment_name = custom && *custom ? std::string("fragment shader ") + custom
                                                        : std::string("fragment shader");
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, "vertex shader");
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, fragment_name);
    p.program = g_sh.CreateProgram();
    g_sh.AttachShader(p.program, vs);
    g_sh.AttachShader(p.program, fs);
    g_sh.LinkProgram(p.program);
    g_sh.DeleteShader(vs);  // kept while attached
    g_sh.DeleteShader(fs);
    GLint ok = 0;
    g_sh.GetProgramiv(p.program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        g_sh.GetProgramiv(p.program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        g_sh.GetProgramInfoLog(p.program, static_cast<GLsizei>(log.size()), nullptr, &log[0]);
        log.resize(std::strlen(log.c_str()));
        throw Error(kRuntimeFailure, "--shading phong: the GLSL program does not link: " + one_line(log));
    }
    for (int i = 0; i < kUniformItems; i++) p.loc[i] = g_sh.GetUniformLocation(p.program, kUniformNames[i]);
    gl.GetError();
    // GL's initial state into the uniforms once, which also checks that each
    // has the type lightlab sets (a fragment shader of one's own may not).
    p.saved = gl;
    p.state = ask_gl();
    g_sh.UseProgram(p.program);
    for (int i = 0; i < kUniformItems; i++) {
        set_uniform(i, p.state[i], false);
        if (gl.GetError() != GL_NO_ERROR)
            throw Error(kRuntimeFailure, std::string("--shading phong: the GLSL program's uniform ") +
                                             kUniformNames[i] + " does not take lightlab's value (declare it " +
                                             (float_item(i) ? "float" : "bool or int") + ")");
    }
    g_sh.UseProgram(0);
    p.current = 0;
    p.uploaded = p.state;
    p.uploaded_valid = true;
    gl.Enable(GL_VERTEX_PROGRAM_TWO_SIDE);  // the facing the vertex shader's colours tell (above)
    gl.GetError();  // nothing of the program's yet: no error of lightlab's stays for it

    // The wrappers go in front of the backend's entries; the exported gl*
    // functions and lightlab's GLUT and GLU call them through `gl`.
#define LL_WRAP(name) gl.name = wrap_##name
    LL_WRAP(Begin); LL_WRAP(End); LL_WRAP(DrawArrays); LL_WRAP(DrawElements); LL_WRAP(DrawRangeElements);
    LL_WRAP(EvalMesh1); LL_WRAP(EvalMesh2); LL_WRAP(Bitmap); LL_WRAP(DrawPixels); LL_WRAP(CopyPixels);
    LL_WRAP(Rectd); LL_WRAP(Rectf); LL_WRAP(Recti); LL_WRAP(Rects);
    LL_WRAP(Rectdv); LL_WRAP(Rectfv); LL_WRAP(Rectiv); LL_WRAP(Rectsv);
    LL_WRAP(RasterPos2d); LL_WRAP(RasterPos2f); LL_WRAP(RasterPos2i); LL_WRAP(RasterPos2s);
    LL_WRAP(RasterPos3d); LL_WRAP(RasterPos3f); LL_WRAP(RasterPos3i); LL_WRAP(RasterPos3s);
    LL_WRAP(RasterPos4d); LL_WRAP(RasterPos4f); LL_WRAP(RasterPos4i); LL_WRAP(RasterPos4s);
    LL_WRAP(RasterPos2dv); LL_WRAP(RasterPos2fv); LL_WRAP(RasterPos2iv); LL_WRAP(RasterPos2sv);
    LL_WRAP(RasterPos3dv); LL_WRAP(RasterPos3fv); LL_WRAP(RasterPos3iv); LL_WRAP(RasterPos3sv);
    LL_WRAP(RasterPos4dv); LL_WRAP(RasterPos4fv); LL_WRAP(RasterPos4iv); LL_WRAP(RasterPos4sv);
    LL_WRAP(CallList); LL_WRAP(CallLists); LL_WRAP(NewList); LL_WRAP(EndList); LL_WRAP(DeleteLists);
    LL_WRAP(Enable); LL_WRAP(Disable); LL_WRAP(ShadeModel); LL_WRAP(PolygonMode); LL_WRAP(ColorMaterial);
    LL_WRAP(PopAttrib); LL_WRAP(GetIntegerv); LL_WRAP(GetFloatv); LL_WRAP(GetDoublev);
    LL_WRAP(LightModelf); LL_WRAP(LightModeli); LL_WRAP(LightModelfv); LL_WRAP(LightModeliv);
    LL_WRAP(Fogf); LL_WRAP(Fogi); LL_WRAP(Fogfv); LL_WRAP(Fogiv);
    LL_WRAP(Materialf); LL_WRAP(Materiali); LL_WRAP(Materialfv); LL_WRAP(Materialiv);
#undef LL_WRAP
    p.on = true;
}

std::string phong_shading_language() {
    const GLubyte *v = gl.GetString(GL_SHADING_LANGUAGE_VERSION);
    return v ? reinterpret_cast<const char *>(v) : "?";
}

}  // namespace ll
