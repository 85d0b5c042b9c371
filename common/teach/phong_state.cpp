// --shading phong: the mirror of the GL state the GLSL program depends on
// (its uniforms, and whether it applies), kept from what the program's
// calls set, asked of GL outside glBegin/glEnd and display lists, and
// compiled into display lists beside the program's own commands.
#include "phong_internal.h"
#include "base/errors.h"

#include "reference/pipeline.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ll::phong {

ShaderTable g_sh;
std::string g_loaded_from;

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
void refresh(bool lists) {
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
void state_set(int item, float v, bool valid) {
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

}  // namespace ll::phong
