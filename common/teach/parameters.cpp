// The table of GL state a student can name, and --set's NAME=VALUE read
// against it (parameters.h says what each part is for; overrides.cpp sets
// the overrides).
#include "parameters.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_warnings.h"

#include "reference/ranges.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <unordered_map>

namespace ll {

namespace {

constexpr double kAny = std::numeric_limits<double>::infinity();

}  // namespace

const std::vector<ParamInfo> &parameter_table() {
    using K = ParamKind;
    static const std::vector<ParamInfo> table = [] {
        std::vector<ParamInfo> t = {
            // glLight*: GL 2.1 Table 2.8, the slide's f_radatten and f_angatten.
            {K::Light, GL_AMBIENT, "GL_AMBIENT", 4, -kAny, kAny, "I_a", "the light's ambient colour"},
            {K::Light, GL_DIFFUSE, "GL_DIFFUSE", 4, -kAny, kAny, "I_l", "the light's diffuse colour"},
            {K::Light, GL_SPECULAR, "GL_SPECULAR", 4, -kAny, kAny, "I_l", "the light's specular colour"},
            {K::Light, GL_POSITION, "GL_POSITION", 4, -kAny, kAny, "P_l",
             "the light's position x,y,z,w (w = 0: a direction), taken through the modelview of the "
             "program's own glLightfv"},
            {K::Light, GL_SPOT_DIRECTION, "GL_SPOT_DIRECTION", 3, -kAny, kAny, "V_light",
             "the axis of the spotlight's cone"},
            {K::Light, GL_SPOT_EXPONENT, "GL_SPOT_EXPONENT", 1, 0, 128, "a_l",
             "the spotlight's exponent: f_angatten = cos^a_l φ"},
            {K::Light, GL_SPOT_CUTOFF, "GL_SPOT_CUTOFF", 1, 0, 90, "θ_l",
             "the half-angle of the spotlight's cone in degrees (180: not a spotlight)"},
            {K::Light, GL_CONSTANT_ATTENUATION, "GL_CONSTANT_ATTENUATION", 1, 0, kAny, "a_0",
             "f_radatten = 1/(a_0 + a_1·d + a_2·d²)"},
            {K::Light, GL_LINEAR_ATTENUATION, "GL_LINEAR_ATTENUATION", 1, 0, kAny, "a_1",
             "f_radatten = 1/(a_0 + a_1·d + a_2·d²)"},
            {K::Light, GL_QUADRATIC_ATTENUATION, "GL_QUADRATIC_ATTENUATION", 1, 0, kAny, "a_2",
             "f_radatten = 1/(a_0 + a_1·d + a_2·d²)"},
            // glMaterial*: the surface's k_a, k_d, k_s, n_s and I_surfemission.
            {K::Material, GL_AMBIENT, "GL_AMBIENT", 4, -kAny, kAny, "k_a", "the ambient reflection coefficient"},
            {K::Material, GL_DIFFUSE, "GL_DIFFUSE", 4, -kAny, kAny, "k_d", "the diffuse reflection coefficient"},
            {K::Material, GL_SPECULAR, "GL_SPECULAR", 4, -kAny, kAny, "k_s",
             "the specular reflection coefficient"},
            {K::Material, GL_EMISSION, "GL_EMISSION", 4, -kAny, kAny, "I_surfemission", "the surface's emission"},
            {K::Material, GL_SHININESS, "GL_SHININESS", 1, 0, 128, "n_s", "the specular exponent"},
            {K::Material, GL_AMBIENT_AND_DIFFUSE, "GL_AMBIENT_AND_DIFFUSE", 4, -kAny, kAny, "k_a = k_d",
             "ambient and diffuse at once"},
            // glLightModel*.
            {K::LightModel, GL_LIGHT_MODEL_AMBIENT, "GL_LIGHT_MODEL_AMBIENT", 4, -kAny, kAny, "I_a",
             "the global ambient light"},
            {K::LightModel, GL_LIGHT_MODEL_LOCAL_VIEWER, "GL_LIGHT_MODEL_LOCAL_VIEWER", 1, 0, 1, "",
             "1: V points to the eye; 0: V = (0,0,1)"},
            {K::LightModel, GL_LIGHT_MODEL_TWO_SIDE, "GL_LIGHT_MODEL_TWO_SIDE", 1, 0, 1, "",
             "1: back faces are lit with their own normal and material"},
            {K::LightModel, GL_LIGHT_MODEL_COLOR_CONTROL, "GL_LIGHT_MODEL_COLOR_CONTROL", 0, 0, 0, "",
             "GL_SEPARATE_SPECULAR_COLOR adds the specular term after texturing"},
            {K::ShadeModel, 0, "GL_SHADE_MODEL", 0, 0, 0, "",
             "GL_FLAT: one colour a primitive; GL_SMOOTH: interpolated (Gouraud)"},
        };
        const std::pair<GLenum, const char *> caps[] = {
            {GL_LIGHTING, "GL_LIGHTING"},         {GL_NORMALIZE, "GL_NORMALIZE"},
            {GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"}, {GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"},
            {GL_DEPTH_TEST, "GL_DEPTH_TEST"},     {GL_CULL_FACE, "GL_CULL_FACE"},
            {GL_BLEND, "GL_BLEND"},               {GL_FOG, "GL_FOG"},
        };
        for (auto &c : caps) t.push_back({K::Capability, c.first, c.second, 0, 0, 0, "", "glEnable / glDisable"});
        static const char *const light_names[kParameterLights] = {"GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT2", "GL_LIGHT3",
                                                         "GL_LIGHT4", "GL_LIGHT5", "GL_LIGHT6", "GL_LIGHT7"};
        for (int i = 0; i < kParameterLights; i++)
            t.push_back({K::Capability, static_cast<GLenum>(GL_LIGHT0 + i), light_names[i], 0, 0, 0, "",
                         "the light, on or off"});
        return t;
    }();
    return table;
}

namespace {

// ---- names

// "light1" -> "GL_LIGHT1": upper case, GL_ prefixed.
std::string gl_name(std::string s) {
    for (char &c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s.rfind("GL_", 0) == 0 ? s : "GL_" + s;
}

// GL_LIGHT0..GL_LIGHT7 -> 0..7; -1 when `s` is no light's name; -2 for a
// GL_LIGHTn past the last light.
int light_index(const std::string &s) {
    if (s.rfind("GL_LIGHT", 0) != 0 || s.size() == 8) return -1;
    for (size_t i = 8; i < s.size(); i++)
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return -1;
    if (s.size() > 9) return -2;
    const int n = s[8] - '0';
    return n < kParameterLights ? n : -2;
}

std::string names_of(ParamKind kind) {
    std::string out;
    for (const ParamInfo &p : parameter_table())
        if (p.kind == kind && !(kind == ParamKind::Capability && light_index(p.name) > 0))
            out += std::string(out.empty() ? "" : ", ") + (light_index(p.name) == 0 ? "GL_LIGHT0..7" : p.name);
    return out;
}

const ParamInfo *find(ParamKind kind, const std::string &name) {
    for (const ParamInfo &p : parameter_table())
        if (p.kind == kind && name == p.name) return &p;
    return nullptr;
}

[[noreturn]] void bad(const std::string &text, const std::string &why) {
    throw Error(kUsageError, "--set " + text + ": " + why);
}

// ---- values

// One number: decimal only (strtod would also take "0x10", "inf" and
// leading blanks), finite.
bool number(const std::string &t, double *out) {
    if (t.empty()) return false;
    for (char c : t)
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' ||
              c == '-'))
            return false;
    char *end = nullptr;
    *out = std::strtod(t.c_str(), &end);
    return *end == '\0' && std::isfinite(*out);
}

std::vector<std::string> split(const std::string &s, char sep) {
    std::vector<std::string> parts;
    size_t start = 0;
    for (;;) {
        const size_t at = s.find(sep, start);
        parts.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

std::string range_text(const ParamInfo &p) {
    auto num = [](double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
        return s;
    };
    if (p.pname == GL_SPOT_CUTOFF && p.kind == ParamKind::Light) return "must be from 0 to 90, or 180";
    if (p.hi == kAny) return "must be at least " + num(p.lo);
    return "must be from " + num(p.lo) + " to " + num(p.hi);
}

// on|off, 1|0, true|false -> 1 or 0; -1 otherwise.
int on_off(const std::string &value) {
    std::string v = value;
    for (char &c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (v == "on" || v == "1" || v == "true" || v == "gl_true") return 1;
    if (v == "off" || v == "0" || v == "false" || v == "gl_false") return 0;
    return -1;
}

// The numbers of `value` for parameter `p`, into s.v.
void take_numbers(const std::string &text, const ParamInfo &p, const std::string &value, Setting *s) {
    const std::vector<std::string> parts = split(value, ',');
    const bool colour = p.components == 4 && p.pname != GL_POSITION;
    const int n = static_cast<int>(parts.size());
    if (p.components == 1 && p.hi == 1 && p.lo == 0) {  // a boolean of the light model
        const int b = on_off(value);
        if (b < 0) bad(text, std::string(p.name) + " is 0 or 1 (or off, on)");
        s->v[0] = static_cast<float>(b);
        s->n = 1;
        return;
    }
    if (n != p.components && !(colour && (n == 3 || n == 1))) {
        const std::string want = p.components == 1   ? "one number"
                                 : p.pname == GL_POSITION ? "4 numbers x,y,z,w (w = 1: a point light at x,y,z; "
                                                            "w = 0: a directional light from x,y,z)"
                                 : colour                 ? "4 numbers r,g,b,a (or 3, with a = 1; or 1, a grey)"
                                                          : std::to_string(p.components) + " numbers x,y,z";
        bad(text, std::string(p.name) + " takes " + want + ", not " + std::to_string(n));
    }
    for (int i = 0; i < n; i++) {
        double d = 0;
        if (!number(parts[i], &d))
            bad(text, "'" + parts[i] + "' is not a number (write decimals: 0.5, 30, 1e-3)");
        const bool cutoff = p.kind == ParamKind::Light && p.pname == GL_SPOT_CUTOFF;
        if (cutoff ? !ref::spot_cutoff_valid(d) : (d < p.lo || d > p.hi))
            bad(text, std::string(p.name) + " (" + p.symbol + ") " + range_text(p));
        if (std::fabs(d) > std::numeric_limits<float>::max()) bad(text, "'" + parts[i] + "' is too large for GL");
        s->v[i] = static_cast<float>(d);
    }
    if (n == 1 && colour) s->v[1] = s->v[2] = s->v[0];  // a grey: k_d = 0.5 is (0.5, 0.5, 0.5)
    if ((n == 3 || n == 1) && colour) s->v[3] = 1.0f;
    s->n = p.components;
}

// GL_FLAT, GL_SMOOTH... for the parameters whose value is a GL name.
GLenum take_choice(const std::string &text, const ParamInfo &p, const std::string &value) {
    const std::string v = gl_name(value);
    std::vector<std::pair<const char *, GLenum>> choices;
    if (p.kind == ParamKind::ShadeModel)
        choices = {{"GL_FLAT", GL_FLAT}, {"GL_SMOOTH", GL_SMOOTH}};
    else
        choices = {{"GL_SINGLE_COLOR", GL_SINGLE_COLOR}, {"GL_SEPARATE_SPECULAR_COLOR", GL_SEPARATE_SPECULAR_COLOR}};
    for (auto &c : choices)
        if (v == c.first) return c.second;
    bad(text, std::string(p.name) + " is " + choices[0].first + " or " + choices[1].first);
}

}  // namespace

std::vector<Setting> parse_setting(const std::string &text) {
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        bad(text, "not of the form NAME=VALUE (e.g. --set GL_LIGHT1.GL_SPOT_CUTOFF=30)");
    const std::string value = text.substr(eq + 1);
    const std::vector<std::string> parts = split(text.substr(0, eq), '.');
    if (parts.size() > 2 || parts[0].empty() || (parts.size() == 2 && parts[1].empty()))
        bad(text, "a name is one GL name (GL_SHADE_MODEL) or two joined by a dot (GL_LIGHT1.GL_SPOT_CUTOFF)");
    const std::string first = gl_name(parts[0]);
    const int light = light_index(first);
    if (light == -2) bad(text, first + ": there are " + std::to_string(kParameterLights) + " lights, GL_LIGHT0 to GL_LIGHT7");

    Setting s{};
    std::vector<Setting> out;
    if (parts.size() == 2) {
        const std::string pname = gl_name(parts[1]);
        std::vector<GLenum> targets;
        ParamKind kind = ParamKind::Light;
        if (light >= 0) {
            targets = {static_cast<GLenum>(GL_LIGHT0 + light)};
        } else if (first == "GL_FRONT" || first == "GL_BACK" || first == "GL_FRONT_AND_BACK") {
            kind = ParamKind::Material;
            if (first != "GL_BACK") targets.push_back(GL_FRONT);
            if (first != "GL_FRONT") targets.push_back(GL_BACK);
        } else {
            bad(text, first + " is neither a light (GL_LIGHT0..7) nor a face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)");
        }
        const ParamInfo *p = find(kind, pname);
        if (!p)
            bad(text, first + " has no parameter " + pname + " (valid: " + names_of(kind) + ")");
        take_numbers(text, *p, value, &s);
        s.kind = kind;
        for (GLenum t : targets) {
            s.target = t;
            if (p->pname == GL_AMBIENT_AND_DIFFUSE) {
                s.pname = GL_AMBIENT;
                out.push_back(s);
                s.pname = GL_DIFFUSE;
                out.push_back(s);
            } else {
                s.pname = p->pname;
                out.push_back(s);
            }
        }
        return out;
    }
    if (const ParamInfo *p = find(ParamKind::LightModel, first)) {
        s.kind = ParamKind::LightModel;
        s.pname = p->pname;
        if (p->components == 0) {
            s.v[0] = static_cast<float>(take_choice(text, *p, value));
            s.n = 1;
        } else {
            take_numbers(text, *p, value, &s);
        }
    } else if (const ParamInfo *p = find(ParamKind::ShadeModel, first)) {
        s.kind = ParamKind::ShadeModel;
        s.v[0] = static_cast<float>(take_choice(text, *p, value));
        s.n = 1;
    } else if (const ParamInfo *p = find(ParamKind::Capability, first)) {
        const int b = on_off(value);
        if (b < 0) bad(text, first + " is on or off (or 1, 0)");
        s.kind = ParamKind::Capability;
        s.pname = p->pname;
        s.v[0] = static_cast<float>(b);
        s.n = 1;
    } else {
        bad(text, "unknown name " + parts[0] + " (valid: GL_LIGHTn.<parameter>, GL_FRONT.<parameter>, GL_BACK." +
                      "<parameter>, GL_FRONT_AND_BACK.<parameter>, " + names_of(ParamKind::LightModel) +
                      ", GL_SHADE_MODEL, " + names_of(ParamKind::Capability) + "; see the README's --set)");
    }
    out.push_back(s);
    return out;
}

const ParamInfo *param_info(const Setting &s) {
    for (const ParamInfo &p : parameter_table()) {
        if (p.kind != s.kind) continue;
        if (s.kind == ParamKind::ShadeModel || p.pname == s.pname) return &p;
    }
    return nullptr;
}

}  // namespace ll
