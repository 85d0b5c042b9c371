// GL errors by name, as they happen: after every GL call a program makes
// outside glBegin/glEnd, the exported function (dispatch.cpp) asks the
// backend for its error; the first time each distinct error comes from a
// function (for a distinct reason), one line on stderr names both, the
// call's arguments and why:
//   materials: GL_INVALID_VALUE from glMaterialf(GL_FRONT, GL_SHININESS, 200.0): shininess must be in [0, 128]
// What the program's own glGetError returns does not change: the error read
// here is kept and handed to the program's next glGetError (GL keeps the
// first error until glGetError; the backends keep one flag, as Mesa does).
#include "gl_errors.h"
#include "base/errors.h"
#include "dispatch.h"

#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ll {

namespace {

GLenum g_pending = GL_NO_ERROR;
std::set<std::pair<std::string, GLenum>> g_reported;

// Keeps `error` for the program's glGetError (GL keeps the first); true the
// first time `what` gives it, when it is to be reported.
bool keep_and_first(const std::string &what, GLenum error) {
    if (g_pending == GL_NO_ERROR) g_pending = error;
    return g_reported.insert({what, error}).second;
}

const char *error_name(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return nullptr;
    }
}

// The declared types and names of a parameter list as the registry writes
// it: "(GLenum face, GLenum pname, const GLfloat *params)".
struct Param {
    std::string type, name;
};
std::vector<Param> parse_params(const char *text) {
    std::vector<Param> out;
    std::string s(text);
    if (s.size() >= 2 && s.front() == '(' && s.back() == ')') s = s.substr(1, s.size() - 2);
    if (s == "void" || s.empty()) return out;
    size_t start = 0;
    while (start <= s.size()) {
        size_t comma = s.find(',', start);
        if (comma == std::string::npos) comma = s.size();
        std::string p = s.substr(start, comma - start);
        while (!p.empty() && p.front() == ' ') p.erase(p.begin());
        const size_t name_at = p.find_last_of(" *");
        Param param;
        param.type = name_at == std::string::npos ? p : p.substr(0, name_at + 1);
        param.name = name_at == std::string::npos ? "" : p.substr(name_at + 1);
        out.push_back(param);
        start = comma + 1;
    }
    return out;
}

std::string float_text(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    std::string s(buf);
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";  // 200 → 200.0 (not inf, nan)
    return s;
}

// An enum argument by the name its parameter gives it: a light as
// GL_LIGHTn (GL_LIGHT0 + n past the eighth), blend factors 0 and 1 as
// GL_ZERO and GL_ONE, a primitive mode 0-9 by its name, other 0s and 1s as
// numbers (the registry's first names for them are GL_FALSE and GL_TRUE).
std::string enum_text(const std::string &function, const Param &p, GLenum v) {
    if ((p.name == "light" || p.name == "cap") && v >= GL_LIGHT0 && v < GL_LIGHT0 + 64)
        return v < GL_LIGHT0 + 8 ? "GL_LIGHT" + std::to_string(v - GL_LIGHT0)
                                 : "GL_LIGHT0 + " + std::to_string(v - GL_LIGHT0);
    if ((p.name == "sfactor" || p.name == "dfactor") && v <= 1) return v ? "GL_ONE" : "GL_ZERO";
    static const char *const kModes[] = {"GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
                                         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
                                         "GL_POLYGON"};
    if (p.name == "mode" && v <= 9 &&
        (function == "glBegin" || function == "glDrawArrays" || function == "glDrawElements"))
        return kModes[v];
    if (v <= 1) return std::to_string(v);
    return gl_enum_name(v);
}

std::string arg_text(const std::string &function, const Param &p, const GlArg &a) {
    if (a.kind == GlArg::Pointer) return p.name.empty() ? "pointer" : p.name;
    if (a.kind == GlArg::Float) return float_text(a.f);
    if (p.type.find("GLenum") != std::string::npos) return enum_text(function, p, static_cast<GLenum>(a.i));
    if (p.type.find("GLboolean") != std::string::npos) return a.i ? "GL_TRUE" : "GL_FALSE";
    if (p.type.find("GLbitfield") != std::string::npos) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(a.i));
        return buf;
    }
    return std::to_string(a.i);
}

bool is_light_param(GLenum pname) {
    return pname == GL_SPOT_CUTOFF || pname == GL_SPOT_EXPONENT || pname == GL_CONSTANT_ATTENUATION ||
           pname == GL_LINEAR_ATTENUATION || pname == GL_QUADRATIC_ATTENUATION;
}

// Why, in words a student reads: the common cases by name, else the error's
// meaning (GL 2.1 §2.5, Table 2.3).
std::string why(const std::string &fn, GLenum error, const std::vector<Param> &params, const std::vector<GlArg> &args) {
    auto enum_arg = [&](size_t i) -> GLenum {
        return i < args.size() && args[i].kind == GlArg::Integer ? static_cast<GLenum>(args[i].i) : 0;
    };
    const bool material = fn.rfind("glMaterial", 0) == 0, light = fn.rfind("glLight", 0) == 0 &&
                                                                   fn.rfind("glLightModel", 0) != 0;
    if (error == GL_INVALID_VALUE && material && enum_arg(1) == GL_SHININESS) return "shininess must be in [0, 128]";
    if (error == GL_INVALID_VALUE && light && enum_arg(1) == GL_SPOT_CUTOFF)
        return "GL_SPOT_CUTOFF must be in [0, 90], or 180 (no spotlight)";
    if (error == GL_INVALID_VALUE && light && enum_arg(1) == GL_SPOT_EXPONENT)
        return "GL_SPOT_EXPONENT must be in [0, 128]";
    if (error == GL_INVALID_VALUE && light && is_light_param(enum_arg(1))) return "attenuation factors must be >= 0";
    if (error == GL_INVALID_ENUM && (light || fn == "glEnable" || fn == "glDisable" || fn == "glIsEnabled")) {
        const GLenum e = enum_arg(0);
        if (e >= GL_LIGHT0 + 8 && e < GL_LIGHT0 + 64)
            return "GL_LIGHT0 + " + std::to_string(e - GL_LIGHT0) + " is past GL_LIGHT7, the last of GL's 8 lights";
    }
    if (error == GL_INVALID_ENUM && (fn == "glEnable" || fn == "glDisable" || fn == "glIsEnabled"))
        return "not a capability GL 1.x can enable";
    if (error == GL_INVALID_OPERATION && fn == "glEnd")
        return last_end_closed_begin()
                   ? "a command between glBegin and this glEnd that GL does not allow there (GL 2.1 §2.6.3: "
                     "only glVertex, glColor, glNormal, glTexCoord, glMaterial, glEdgeFlag, glCallList and "
                     "glEvalCoord may come between)"
                   : "glEnd without its glBegin";
    if (error == GL_STACK_OVERFLOW && fn == "glPushMatrix")
        return "the current matrix stack is full: a glPushMatrix without its glPopMatrix?";
    if (error == GL_STACK_UNDERFLOW && fn == "glPopMatrix")
        return "the current matrix stack is empty: a glPopMatrix without its glPushMatrix";
    if (error == GL_STACK_OVERFLOW && fn == "glPushAttrib") return "the attribute stack is full: a push without its pop?";
    if (error == GL_STACK_UNDERFLOW && fn == "glPopAttrib") return "the attribute stack is empty: a pop without its push";
    (void)params;
    switch (error) {
    case GL_INVALID_ENUM: return "an enum this call does not take";
    case GL_INVALID_VALUE: return "a value out of the range this call takes";
    case GL_INVALID_OPERATION: return "not allowed now (between glBegin and glEnd, or in the state GL is in)";
    case GL_STACK_OVERFLOW: return "the stack is full";
    case GL_STACK_UNDERFLOW: return "the stack is empty";
    case GL_OUT_OF_MEMORY: return "GL is out of memory";
    default: return "an error GL 1.x does not name";
    }
}

}  // namespace

std::string call_text(const char *function, const char *params_text, const std::vector<GlArg> &args) {
    const std::vector<Param> params = parse_params(params_text);
    std::string call = std::string(function) + "(";
    for (size_t i = 0; i < args.size(); i++) {
        if (i) call += ", ";
        call += arg_text(function, i < params.size() ? params[i] : Param{}, args[i]);
    }
    return call + ")";
}

void gl_error_after(const char *function, const char *params_text, GLenum error, const std::vector<GlArg> &args) {
    const std::vector<Param> params = parse_params(params_text);
    const std::string reason = why(function, error, params, args);
    // Once per function, error and reason: the same mistake in a loop is one line.
    if (!keep_and_first(std::string(function) + ": " + reason, error)) return;
    const std::string call = call_text(function, params_text, args);
    const char *name = error_name(error);
    std::fprintf(stderr, "%s: %s from %s: %s\n", program_name().c_str(),
                 name ? name : gl_enum_name(error).c_str(), call.c_str(), reason.c_str());
}

void gl_error_from(const char *call) {
    if (!gl.GetError || inside_begin_end()) return;
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR || !keep_and_first(call, e)) return;
    const char *name = error_name(e);
    std::fprintf(stderr, "%s: %s from %s (lightlab's GLUT called GL for it)\n", program_name().c_str(),
                 name ? name : gl_enum_name(e).c_str(), call);
}

GLenum take_gl_error() {
    const GLenum e = g_pending != GL_NO_ERROR ? g_pending : gl.GetError();
    g_pending = GL_NO_ERROR;
    return e;
}

}  // namespace ll
