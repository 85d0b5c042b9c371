// The differential fuzzer's programs: one GL, GLU or GLUT call a line,
// "glLightfv GL_LIGHT0 GL_POSITION 1 2 3 0", so that a program is easy to
// generate, to shrink (drop lines) and to print as C (one statement a line).
// fuzz-player runs such a file as a lightlab program; lightlab-fuzz
// generates them, compares the reference with Mesa, shrinks the failures.
#pragma once

#include <lightlab/glut.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace fuzz {

struct EnumName {
    const char *name;
    GLenum value;
};

// Every enum a fuzz program may use.
inline const std::vector<EnumName> &enums() {
    static const std::vector<EnumName> list = {
#define E(n) {#n, n}
        E(GL_LIGHTING), E(GL_LIGHT0), E(GL_LIGHT1), E(GL_LIGHT2), E(GL_DEPTH_TEST), E(GL_NORMALIZE),
        E(GL_RESCALE_NORMAL), E(GL_BLEND), E(GL_CULL_FACE), E(GL_COLOR_MATERIAL), E(GL_FLAT), E(GL_SMOOTH),
        E(GL_PROJECTION), E(GL_MODELVIEW), E(GL_AMBIENT), E(GL_DIFFUSE), E(GL_SPECULAR), E(GL_POSITION),
        E(GL_SPOT_DIRECTION), E(GL_SPOT_CUTOFF), E(GL_SPOT_EXPONENT), E(GL_CONSTANT_ATTENUATION),
        E(GL_LINEAR_ATTENUATION), E(GL_QUADRATIC_ATTENUATION), E(GL_EMISSION), E(GL_SHININESS),
        E(GL_AMBIENT_AND_DIFFUSE), E(GL_FRONT), E(GL_BACK), E(GL_FRONT_AND_BACK), E(GL_LIGHT_MODEL_AMBIENT),
        E(GL_LIGHT_MODEL_LOCAL_VIEWER), E(GL_LIGHT_MODEL_TWO_SIDE), E(GL_SRC_ALPHA), E(GL_ONE_MINUS_SRC_ALPHA),
        E(GL_ONE), E(GL_ZERO), E(GL_CW), E(GL_CCW), E(GL_LESS), E(GL_LEQUAL), E(GL_TRIANGLES),
        E(GL_TRIANGLE_STRIP), E(GL_TRIANGLE_FAN), E(GL_QUADS), E(GL_QUAD_STRIP), E(GL_POLYGON), E(GL_LINES),
        E(GL_LINE_STRIP), E(GL_LINE_LOOP), E(GL_POINTS), E(GL_GREATER),
        // per-fragment state (glPushAttrib around an object)
        E(GL_SCISSOR_TEST), E(GL_ALPHA_TEST), E(GL_GEQUAL), E(GL_NOTEQUAL), E(GL_LINE), E(GL_POINT), E(GL_FILL),
        E(GL_CLIP_PLANE0), E(GL_CLIP_PLANE1), E(GL_POLYGON_OFFSET_FILL), E(GL_POLYGON_OFFSET_LINE), E(GL_POLYGON_OFFSET_POINT), E(GL_SCISSOR_BOX),
        E(GL_ALPHA_TEST_FUNC), E(GL_ALPHA_TEST_REF), E(GL_POLYGON_OFFSET_FACTOR), E(GL_POLYGON_OFFSET_UNITS),
        E(GL_ATTRIB_STACK_DEPTH), E(GL_POLYGON_MODE),
        // fog
        E(GL_FOG), E(GL_FOG_MODE), E(GL_FOG_DENSITY), E(GL_FOG_START), E(GL_FOG_END), E(GL_FOG_COLOR),
        E(GL_LINEAR), E(GL_EXP), E(GL_EXP2),
        // GLU's quadric settings
        E(GLU_FILL), E(GLU_LINE), E(GLU_SILHOUETTE), E(GLU_POINT), E(GLU_SMOOTH), E(GLU_FLAT), E(GLU_NONE),
        E(GLU_OUTSIDE), E(GLU_INSIDE),
        // queried by the state dump
        E(GL_SHADE_MODEL), E(GL_MATRIX_MODE), E(GL_MODELVIEW_STACK_DEPTH), E(GL_PROJECTION_STACK_DEPTH),
        E(GL_BLEND_SRC), E(GL_BLEND_DST), E(GL_CULL_FACE_MODE), E(GL_FRONT_FACE), E(GL_DEPTH_FUNC),
        E(GL_COLOR_MATERIAL_FACE), E(GL_COLOR_MATERIAL_PARAMETER), E(GL_VIEWPORT), E(GL_CURRENT_COLOR),
        E(GL_CURRENT_NORMAL), E(GL_COLOR_CLEAR_VALUE), E(GL_LINE_WIDTH), E(GL_POINT_SIZE),
        E(GL_MODELVIEW_MATRIX), E(GL_PROJECTION_MATRIX),
#undef E
    };
    return list;
}

// An enum by name, or as a number ("0x4008": GL_LIGHT0 + 8) for the
// invalid values the error fuzzing passes.
inline bool enum_value(const std::string &name, GLenum *out) {
    if (name.compare(0, 2, "0x") == 0 && name.size() > 2) {
        char *end = nullptr;
        const unsigned long v = std::strtoul(name.c_str() + 2, &end, 16);
        *out = static_cast<GLenum>(v);
        return *end == '\0';
    }
    for (const EnumName &e : enums())
        if (name == e.name) {
            *out = e.value;
            return true;
        }
    return false;
}

// A call: its name and its arguments as written (numbers or enum names).
struct Call {
    std::string name;
    std::vector<std::string> args;
};

inline Call parse_call(const std::string &line) {
    Call c;
    std::stringstream s(line);
    s >> c.name;
    for (std::string a; s >> a;) c.args.push_back(a);
    return c;
}

inline std::string format_call(const Call &c) {
    std::string line = c.name;
    for (const auto &a : c.args) line += " " + a;
    return line;
}

// ---- the state dump ("state" in a program) ------------------------------------
// What the error fuzzing compares besides glGetError: after an erroneous call
// GL must have changed nothing (§2.5), so every setting the fuzz programs
// touch is read back and printed, one query a line:
//   glGetLightfv GL_LIGHT0 GL_SPOT_CUTOFF = 180
// Each buffer starts at -7, so a query that GL refuses (inside glBegin/glEnd)
// prints -7 on every implementation. fuzz-player runs this table; the C
// repro gets it as print_state() (state_c_function), so both print the same.
struct StateQuery {
    const char *call;  // glIsEnabled, glGetIntegerv, glGetFloatv, glGetLightfv, glGetMaterialfv
    const char *a, *b; // the enums (b only for glGetLightfv / glGetMaterialfv)
    int n;             // values printed
};

inline const std::vector<StateQuery> &state_queries() {
    static const std::vector<StateQuery> list = [] {
        std::vector<StateQuery> q;
        for (const char *cap : {"GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT2", "GL_DEPTH_TEST", "GL_NORMALIZE",
                                "GL_RESCALE_NORMAL", "GL_BLEND", "GL_CULL_FACE", "GL_COLOR_MATERIAL", "GL_SCISSOR_TEST",
                                "GL_ALPHA_TEST", "GL_CLIP_PLANE0", "GL_CLIP_PLANE1", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                                "GL_POLYGON_OFFSET_POINT", "GL_FOG"})
            q.push_back({"glIsEnabled", cap, nullptr, 1});
        for (const char *pname : {"GL_SHADE_MODEL", "GL_MATRIX_MODE", "GL_MODELVIEW_STACK_DEPTH",
                                  "GL_PROJECTION_STACK_DEPTH", "GL_BLEND_SRC", "GL_BLEND_DST", "GL_CULL_FACE_MODE",
                                  "GL_FRONT_FACE", "GL_DEPTH_FUNC", "GL_COLOR_MATERIAL_FACE",
                                  "GL_COLOR_MATERIAL_PARAMETER", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                                  "GL_LIGHT_MODEL_TWO_SIDE"})
            q.push_back({"glGetIntegerv", pname, nullptr, 1});
        q.push_back({"glGetIntegerv", "GL_VIEWPORT", nullptr, 4});
        q.push_back({"glGetIntegerv", "GL_SCISSOR_BOX", nullptr, 4});
        q.push_back({"glGetIntegerv", "GL_POLYGON_MODE", nullptr, 2});
        for (const char *pname : {"GL_ALPHA_TEST_FUNC", "GL_ATTRIB_STACK_DEPTH", "GL_FOG_MODE"})
            q.push_back({"glGetIntegerv", pname, nullptr, 1});
        for (const char *pname : {"GL_ALPHA_TEST_REF", "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS",
                                  "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END"})
            q.push_back({"glGetFloatv", pname, nullptr, 1});
        q.push_back({"glGetFloatv", "GL_FOG_COLOR", nullptr, 4});
        q.push_back({"glGetFloatv", "GL_CURRENT_COLOR", nullptr, 4});
        q.push_back({"glGetFloatv", "GL_CURRENT_NORMAL", nullptr, 3});
        q.push_back({"glGetFloatv", "GL_LIGHT_MODEL_AMBIENT", nullptr, 4});
        q.push_back({"glGetFloatv", "GL_COLOR_CLEAR_VALUE", nullptr, 4});
        q.push_back({"glGetFloatv", "GL_LINE_WIDTH", nullptr, 1});
        q.push_back({"glGetFloatv", "GL_POINT_SIZE", nullptr, 1});
        q.push_back({"glGetFloatv", "GL_MODELVIEW_MATRIX", nullptr, 16});
        q.push_back({"glGetFloatv", "GL_PROJECTION_MATRIX", nullptr, 16});
        for (const char *light : {"GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT2"}) {
            for (const char *pname : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION"})
                q.push_back({"glGetLightfv", light, pname, 4});
            q.push_back({"glGetLightfv", light, "GL_SPOT_DIRECTION", 3});
            for (const char *pname : {"GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                                      "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"})
                q.push_back({"glGetLightfv", light, pname, 1});
        }
        for (const char *face : {"GL_FRONT", "GL_BACK"}) {
            for (const char *pname : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"})
                q.push_back({"glGetMaterialfv", face, pname, 4});
            q.push_back({"glGetMaterialfv", face, "GL_SHININESS", 1});
        }
        return q;
    }();
    return list;
}

inline std::string state_label(const StateQuery &q) {
    return std::string(q.call) + " " + q.a + (q.b ? std::string(" ") + q.b : std::string());
}

// One line of the dump, as both the player and the C repro print it.
inline void print_state_line(const char *label, const GLfloat *v, int n) {
    std::printf("%s =", label);
    for (int i = 0; i < n; i++) std::printf(" %.9g", static_cast<double>(v[i]));
    std::printf("\n");
}

// The dump as C, for the repro: the same queries in the same order.
inline std::string state_c_function() {
    std::string s = "static void show(const char *what, const GLfloat *v, int n)\n{\n"
                    "    int i;\n    printf(\"%s =\", what);\n"
                    "    for (i = 0; i < n; i++) printf(\" %.9g\", (double)v[i]);\n    printf(\"\\n\");\n}\n\n"
                    "/* Every setting the fuzz programs touch; -7 where GL refused the query. */\n"
                    "static void print_state(void)\n{\n    GLfloat f[16];\n    GLint n[16];\n    int i;\n";
    for (const StateQuery &q : state_queries()) {
        const std::string label = "\"" + state_label(q) + "\"", count = std::to_string(q.n);
        const std::string call = q.call;
        s += "    for (i = 0; i < 16; i++) { f[i] = -7; n[i] = -7; }\n";
        if (call == "glIsEnabled")
            s += "    f[0] = (GLfloat)glIsEnabled(" + std::string(q.a) + ");\n";
        else if (call == "glGetIntegerv")
            s += "    glGetIntegerv(" + std::string(q.a) + ", n);\n    for (i = 0; i < " + count +
                 "; i++) f[i] = (GLfloat)n[i];\n";
        else if (call == "glGetFloatv")
            s += "    glGetFloatv(" + std::string(q.a) + ", f);\n";
        else
            s += "    " + call + "(" + q.a + ", " + q.b + ", f);\n";
        s += "    show(" + label + ", f, " + count + ");\n";
    }
    return s + "}\n";
}

// Whether a call takes the program's quadric (fuzz-player and the repro make one).
inline bool uses_quadric(const Call &c) {
    return c.name == "gluQuadricDrawStyle" || c.name == "gluQuadricNormals" || c.name == "gluQuadricOrientation" ||
           c.name == "gluQuadricTexture" || c.name == "gluSphere" || c.name == "gluCylinder" || c.name == "gluDisk" ||
           c.name == "gluPartialDisk";
}

// The call as one C statement.
inline std::string c_statement(const Call &c) {
    auto list = [&](size_t from) {
        std::string s;
        for (size_t i = from; i < c.args.size(); i++) s += (i > from ? ", " : "") + c.args[i];
        return s;
    };
    if (c.name == "glClear") return "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);";
    if (c.name == "glGetError") return "printf(\"glGetError = 0x%04X\\n\", glGetError());";
    if (c.name == "state") return "print_state();";
    // GLU's quadric calls take the program's one quadric, q, first.
    if (c.name.compare(0, 3, "glu") == 0 && (c.name.find("Quadric") != std::string::npos || c.name == "gluSphere" ||
                                             c.name == "gluCylinder" || c.name.find("Disk") != std::string::npos))
        return c.name + "(q" + (c.args.empty() ? std::string() : ", " + list(0)) + ");";
    if (c.name == "repeat") {  // "repeat N glPushMatrix": one call N times
        Call inner{c.args.size() > 1 ? c.args[1] : "", {c.args.begin() + std::min<size_t>(2, c.args.size()), c.args.end()}};
        return "{ int i; for (i = 0; i < " + (c.args.empty() ? std::string("0") : c.args[0]) + "; i++) " +
               c_statement(inner) + " }";
    }
    if (c.name == "glClipPlane")  // glClipPlane P a b c d -> { GLdouble v[] = {a, b, c, d}; glClipPlane(P, v); }
        return "{ GLdouble v[] = {" + list(1) + "}; glClipPlane(" + (c.args.empty() ? "" : c.args[0]) + ", v); }";
    const bool vector = c.name.size() > 2 && c.name.compare(c.name.size() - 2, 2, "fv") == 0;
    if (vector) {
        // glLightfv L P x y z w -> { GLfloat v[] = {x, y, z, w}; glLightfv(L, P, v); }
        const size_t enums_first = c.name == "glLightModelfv" || c.name == "glFogfv" ? 1 : 2;
        std::string head;
        for (size_t i = 0; i < enums_first && i < c.args.size(); i++) head += c.args[i] + ", ";
        return "{ GLfloat v[] = {" + list(enums_first) + "}; " + c.name + "(" + head + "v); }";
    }
    return c.name + "(" + list(0) + ");";
}

}  // namespace fuzz
