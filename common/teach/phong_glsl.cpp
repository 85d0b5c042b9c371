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
#include "phong.h"
#include "base/errors.h"
#include "phong_internal.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace ll {

namespace {

using namespace phong;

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

using namespace phong;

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

namespace {

// The backend's GL has GLSL: every shader entry from its loader, and a GL
// of 2.0 or later (a loader may hand out entries the context cannot run).
void check_glsl(const std::string &backend) {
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
}

// Compiles and links lightlab's program (or the fragment shader
// LIGHTLAB_PHONG_FRAGMENT_SHADER names, for an experiment of one's own).
void build_program(Phong &p) {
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
}

// GL's initial state into the uniforms once, which also checks that each
// has the type lightlab sets (a fragment shader of one's own may not).
void upload_initial_state(Phong &p) {
    for (int i = 0; i < kUniformItems; i++) p.loc[i] = g_sh.GetUniformLocation(p.program, kUniformNames[i]);
    gl.GetError();
    p.saved = gl;  // the backend's own entries, before the wrappers go in front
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
    gl.Enable(GL_VERTEX_PROGRAM_TWO_SIDE);  // the facing the vertex shader's colours tell (phong_shaders.cpp)
    gl.GetError();  // nothing of the program's yet: no error of lightlab's stays for it
}

// The wrappers go in front of the backend's entries; the exported gl*
// functions and lightlab's GLUT and GLU call them through `gl`.
void install_wrappers() {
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
}

}  // namespace

void start_phong_shading(const std::string &backend) {
    Phong &p = ph();
    if (p.on) return;
    check_glsl(backend);
    build_program(p);
    upload_initial_state(p);
    install_wrappers();
    p.on = true;
}

std::string phong_shading_language() {
    const GLubyte *v = gl.GetString(GL_SHADING_LANGUAGE_VERSION);
    return v ? reinterpret_cast<const char *>(v) : "?";
}

}  // namespace ll
