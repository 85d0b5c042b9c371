// The differential fuzzer's programs: one GL, GLU or GLUT call a line,
// "glLightfv GL_LIGHT0 GL_POSITION 1 2 3 0", so that a program is easy to
// generate, to shrink (drop lines) and to print as C (one statement a line).
// fuzz-player runs such a file as a lightlab program; lightlab-fuzz
// generates them, compares the reference with Mesa, shrinks the failures.
#pragma once

#include <lightlab/glut.h>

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
        E(GL_LINE_STRIP), E(GL_LINE_LOOP), E(GL_POINTS),
#undef E
    };
    return list;
}

inline bool enum_value(const std::string &name, GLenum *out) {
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

// The call as one C statement.
inline std::string c_statement(const Call &c) {
    auto list = [&](size_t from) {
        std::string s;
        for (size_t i = from; i < c.args.size(); i++) s += (i > from ? ", " : "") + c.args[i];
        return s;
    };
    if (c.name == "glClear") return "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);";
    const bool vector = c.name.size() > 2 && c.name.compare(c.name.size() - 2, 2, "fv") == 0;
    if (vector) {
        // glLightfv L P x y z w -> { GLfloat v[] = {x, y, z, w}; glLightfv(L, P, v); }
        const size_t enums_first = c.name == "glLightModelfv" ? 1 : 2;
        std::string head;
        for (size_t i = 0; i < enums_first && i < c.args.size(); i++) head += c.args[i] + ", ";
        return "{ GLfloat v[] = {" + list(enums_first) + "}; " + c.name + "(" + head + "v); }";
    }
    return c.name + "(" + list(0) + ");";
}

}  // namespace fuzz
