// --shading phong on GLSL, inside (phong_glsl.cpp's files): the GL 2.0
// entries of lightlab's own table, the state its program depends on, and
// what the wrappers (phong_glsl.cpp) ask of the state's mirror
// (phong_state.cpp). The GLSL program itself is phong_shaders.cpp.
#pragma once

#include "dispatch/dispatch.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace ll::phong {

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
extern ShaderTable g_sh;
extern std::string g_loaded_from;  // the backend that filled g_sh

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
inline const char *const kUniformNames[kUniformItems] = {
    "ll_light[0]", "ll_light[1]", "ll_light[2]", "ll_light[3]", "ll_light[4]", "ll_light[5]", "ll_light[6]",
    "ll_light[7]", "ll_lighting", "ll_local_viewer", "ll_two_side", "ll_separate_specular", "ll_color_material",
    "ll_color_material_face", "ll_color_material_mode", "ll_normalize", "ll_rescale_normal", "ll_fog",
    "ll_fog_mode", "ll_fog_exp_scale", "ll_fog_exp2_scale"};
inline bool float_item(int i) { return i == kFogExpScale || i == kFogExp2Scale; }

using State = std::array<float, kItems>;

// Phong applies (reference/raster.cpp phong_planes): lit, smooth, a face
// filled; and lightlab's program does not texture.
inline bool phong_applies(const State &s) {
    return s[kLighting] != 0 && s[kSmooth] != 0 && (s[kFrontFill] != 0 || s[kBackFill] != 0) && s[kTexture1D] == 0 &&
           s[kTexture2D] == 0 && s[kTexture3D] == 0 && s[kTextureCube] == 0;
    // One face filled is enough: the program shades the filled faces as the
    // reference does, and the other face's lines or points per fragment
    // too, where the reference lights them per vertex (refresh warns); GL
    // itself would draw the filled faces by Gouraud, a far larger difference.
}

// GL_EXP and GL_EXP2's factor 2^−(c·scale) and 2^−(c·scale)²: the density
// over ln 2 or √ln 2, in double, as Mesa's fog parameters (the reference's fog_of).
inline void fog_scales(float density, float *exp_scale, float *exp2_scale) {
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
inline Phong &ph() {
    static Phong &p = *new Phong;  // never destroyed: a program may exit() anywhere
    return p;
}

// The two halves of the GLSL program (phong_shaders.cpp).
extern const char *const kVertexShader;
extern const char *const kFragmentShader;

// phong_state.cpp
std::string one_line(const std::string &log);
GLuint compile(GLenum kind, const std::string &source, const std::string &what);
std::string read_file(const char *path);
bool enabled(GLenum cap);
GLint integer(GLenum pname);
State ask_gl();
void use(GLuint program);
void set_uniform(int item, float v, bool direct);
void refresh(bool lists = false);
bool compiling();
void compile_binding(Binding b);
bool is_decision(int item);
void compile_filled_draw();
void compile_set(int item, float v);
void say_indeterminate(const char *why);
bool filled_mode(GLenum mode);
void before_draw(bool filled);
void state_set(int item, float v, bool valid = true);
void before_lists(const std::vector<GLuint> &names);
void after_lists(const std::vector<GLuint> &names);
std::vector<GLuint> list_names(GLsizei n, GLenum type, const void *lists);

}  // namespace ll::phong
