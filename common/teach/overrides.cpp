// --set's overrides of the table's state (parameters.h): set once after the
// context is made and again after each of the program's own calls that set
// the same state; and the window's parameter panel's side of them.
#include "parameters.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_warnings.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <unordered_map>

namespace ll {

namespace {

std::vector<Setting> g_settings;  // one a piece of state, the last --set (or panel change) for it
std::vector<Setting> g_command_line;  // the --set options alone

bool same_state(const Setting &a, ParamKind kind, GLenum target, GLenum pname) {
    return a.kind == kind && a.target == target && a.pname == pname;
}

// Runs `set` with the modelview `m` (the program's, at its own call) and
// puts the program's matrix mode and modelview back.
void with_modelview(const GLfloat m[16], const std::function<void()> &set) {
    GLint mode = GL_MODELVIEW;
    gl.GetIntegerv(GL_MATRIX_MODE, &mode);
    gl.MatrixMode(GL_MODELVIEW);
    gl.PushMatrix();
    gl.LoadMatrixf(m);
    set();
    gl.PopMatrix();
    gl.MatrixMode(static_cast<GLenum>(mode));
}

void set_one(const Setting &s) {
    switch (s.kind) {
        case ParamKind::Light:
            gl.Lightfv(s.target, s.pname, s.v);
            break;
        case ParamKind::Material:
            gl.Materialfv(s.target, s.pname, s.v);
            break;
        case ParamKind::LightModel:
            if (s.pname == GL_LIGHT_MODEL_AMBIENT)
                gl.LightModelfv(s.pname, s.v);
            else
                gl.LightModeli(s.pname, static_cast<GLint>(s.v[0]));
            break;
        case ParamKind::ShadeModel:
            gl.ShadeModel(static_cast<GLenum>(s.v[0]));
            break;
        case ParamKind::Capability:
            if (s.v[0] != 0)
                gl.Enable(s.pname);
            else
                gl.Disable(s.pname);
            ta_enable(s.pname, s.v[0] != 0);
            break;
    }
}

// ---- what the program sets: every state its calls set, for the panel's
// rows, with a light's position and spot direction as the program gave
// them and the modelview they went through.
struct Given {
    bool used = false;
    bool has_given = false;
    float v[4] = {0, 0, 0, 0};
    GLfloat modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};
const GLfloat kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
bool g_record_given = false;

// Every state in the table's order: lights 0..7 with each light parameter,
// then GL_FRONT and GL_BACK with each material parameter, the light model,
// the shade model and the capabilities.
const std::vector<State> &all_states() {
    static const std::vector<State> states = [] {
        std::vector<State> v;
        for (int i = 0; i < kParameterLights; i++)
            for (const ParamInfo &p : parameter_table())
                if (p.kind == ParamKind::Light) v.push_back({&p, static_cast<GLenum>(GL_LIGHT0 + i)});
        for (GLenum face : {GL_FRONT, GL_BACK})
            for (const ParamInfo &p : parameter_table())
                if (p.kind == ParamKind::Material && p.pname != GL_AMBIENT_AND_DIFFUSE) v.push_back({&p, face});
        for (const ParamInfo &p : parameter_table())
            if (p.kind != ParamKind::Light && p.kind != ParamKind::Material) v.push_back({&p, 0});
        return v;
    }();
    return states;
}

unsigned long long state_key(ParamKind kind, GLenum target, GLenum pname) {
    return (static_cast<unsigned long long>(kind) << 48) | (static_cast<unsigned long long>(target) << 24) | pname;
}

// The index of a state in all_states(), or -1.
int state_index(ParamKind kind, GLenum target, GLenum pname) {
    static const std::unordered_map<unsigned long long, int> index = [] {
        std::unordered_map<unsigned long long, int> m;
        const std::vector<State> &states = all_states();
        for (size_t i = 0; i < states.size(); i++)
            m[state_key(states[i].info->kind, states[i].target, states[i].info->pname)] = static_cast<int>(i);
        return m;
    }();
    auto it = index.find(state_key(kind, target, pname));
    return it == index.end() ? -1 : it->second;
}

std::vector<Given> &given() {
    static std::vector<Given> g(all_states().size());
    return g;
}

// The program's call set (kind, target, pname): it is now used; and the
// override, if there is one, is set again so the program's value never
// stays.
void program_set(ParamKind kind, GLenum target, GLenum pname, const float *values) {
    const int i = state_index(kind, target, pname);
    if (i < 0) return;  // not a state of the table (or not a valid call)
    const bool inside = inside_begin_end();
    // Only glMaterial is a GL call between glBegin and glEnd; any other
    // there was an error of the program's and changed nothing.
    if (inside && kind != ParamKind::Material) return;
    Given &g = given()[i];
    g.used = true;
    if (values && g_record_given) {
        const int n = pname == GL_POSITION ? 4 : 3;
        for (int k = 0; k < n; k++) g.v[k] = values[k];
        g.has_given = true;
        gl.GetFloatv(GL_MODELVIEW_MATRIX, g.modelview);
    }
    if (g_settings.empty()) return;
    bool any = false;
    for (const Setting &s : g_settings)
        if (same_state(s, kind, target, pname)) {
            set_one(s);
            any = true;
        }
    // The values were checked when --set was read, so GL takes them; the
    // error flag stays the program's (glGetError is not a call there).
    if (any && !inside) gl.GetError();
}

// A setting as the program would make it: a light's position or spot
// direction through the modelview of the program's own call.
void set_as_program(const Setting &s) {
    const int i = state_index(s.kind, s.target, s.pname);
    if (s.kind == ParamKind::Light && (s.pname == GL_POSITION || s.pname == GL_SPOT_DIRECTION) && i >= 0) {
        const Given &g = given()[i];
        with_modelview(g.has_given ? g.modelview : kIdentity, [&] { set_one(s); });
    } else {
        set_one(s);
    }
}

// The panel's changes, and what each state was before the first of them
// (GL's own value, read back; a position in eye coordinates).
struct Before {
    Setting setting;
    bool eye_coordinates;  // a position or spot direction read back from GL: set through the identity
};
std::vector<Before> g_before;

// `s` into `settings`, in place of the one for the same state (a later one wins).
void replace_setting(std::vector<Setting> &settings, const Setting &s) {
    for (auto it = settings.begin(); it != settings.end(); ++it)
        if (same_state(*it, s.kind, s.target, s.pname)) {
            settings.erase(it);
            break;
        }
    settings.push_back(s);
}

}  // namespace

void set_overrides(std::vector<Setting> settings) {
    g_settings.clear();
    for (const Setting &s : settings) replace_setting(g_settings, s);
    g_command_line = g_settings;
}

bool overrides_active() { return !g_settings.empty(); }

void apply_overrides() {
    for (const Setting &s : g_settings) set_one(s);
    if (!g_settings.empty()) gl.GetError();
}

void record_given_values(bool on) { g_record_given = on; }

void override_after_light(GLenum light, GLenum pname, const float *values) {
    program_set(ParamKind::Light, light, pname,
                pname == GL_POSITION || pname == GL_SPOT_DIRECTION ? values : nullptr);
}

void override_after_material(GLenum face, GLenum pname) {
    for (GLenum f : {GL_FRONT, GL_BACK}) {
        if (face != f && face != GL_FRONT_AND_BACK) continue;
        if (pname == GL_AMBIENT_AND_DIFFUSE) {
            program_set(ParamKind::Material, f, GL_AMBIENT, nullptr);
            program_set(ParamKind::Material, f, GL_DIFFUSE, nullptr);
        } else {
            program_set(ParamKind::Material, f, pname, nullptr);
        }
    }
}

void override_after_light_model(GLenum pname) { program_set(ParamKind::LightModel, 0, pname, nullptr); }
void override_after_shade_model() { program_set(ParamKind::ShadeModel, 0, 0, nullptr); }
void override_after_capability(GLenum cap) { program_set(ParamKind::Capability, 0, cap, nullptr); }

// ---- the panel's side

std::vector<State> used_states() {
    std::vector<State> out;
    const std::vector<State> &states = all_states();
    for (size_t i = 0; i < states.size(); i++) {
        const State &st = states[i];
        bool set = given()[i].used;
        for (const Setting &s : g_settings) set |= same_state(s, st.info->kind, st.target, st.info->pname);
        if (set) out.push_back(st);
    }
    return out;
}

std::string state_name(const State &st) {
    std::string target;
    if (st.info->kind == ParamKind::Light) target = "GL_LIGHT" + std::to_string(st.target - GL_LIGHT0) + ".";
    if (st.info->kind == ParamKind::Material) target = st.target == GL_FRONT ? "GL_FRONT." : "GL_BACK.";
    return target + st.info->name;
}

int state_components(const State &st) { return st.info->components > 0 ? st.info->components : 1; }

void state_value(const State &st, float v[4]) {
    v[0] = v[1] = v[2] = v[3] = 0;
    const ParamInfo &p = *st.info;
    for (const Setting &s : g_settings)
        if (same_state(s, p.kind, st.target, p.pname)) {
            for (int k = 0; k < 4; k++) v[k] = s.v[k];
            return;
        }
    const int i = state_index(p.kind, st.target, p.pname);
    GLint n = 0;
    switch (p.kind) {
        case ParamKind::Light:
            if (i >= 0 && given()[i].has_given) {
                for (int k = 0; k < 4; k++) v[k] = given()[i].v[k];
                return;
            }
            gl.GetLightfv(st.target, p.pname, v);
            break;
        case ParamKind::Material:
            gl.GetMaterialfv(st.target, p.pname, v);
            break;
        case ParamKind::LightModel:
            if (p.pname == GL_LIGHT_MODEL_AMBIENT) {
                gl.GetFloatv(p.pname, v);
            } else {
                gl.GetIntegerv(p.pname, &n);
                v[0] = static_cast<float>(n);
            }
            break;
        case ParamKind::ShadeModel:
            gl.GetIntegerv(GL_SHADE_MODEL, &n);
            v[0] = static_cast<float>(n);
            break;
        case ParamKind::Capability:
            v[0] = gl.IsEnabled(p.pname) ? 1.0f : 0.0f;
            break;
    }
    gl.GetError();
}

void panel_set(const State &st, const float v[4]) {
    const ParamInfo &p = *st.info;
    Setting s{p.kind, st.target, p.kind == ParamKind::ShadeModel ? 0u : p.pname, state_components(st), {}};
    for (int k = 0; k < 4; k++) s.v[k] = v[k];
    bool before = false;
    for (const Before &b : g_before) before |= same_state(b.setting, s.kind, s.target, s.pname);
    if (!before) {  // what GL holds now, to go back to
        Before b{s, p.kind == ParamKind::Light && (p.pname == GL_POSITION || p.pname == GL_SPOT_DIRECTION)};
        if (b.eye_coordinates)
            gl.GetLightfv(st.target, p.pname, b.setting.v);
        else
            state_value(st, b.setting.v);
        g_before.push_back(b);
    }
    replace_setting(g_settings, s);
    set_as_program(s);
    gl.GetError();
}

void panel_reset() {
    g_settings = g_command_line;
    for (const Before &b : g_before) {
        const Setting &was = b.setting;
        bool from_command_line = false;
        for (const Setting &c : g_command_line)
            if (same_state(c, was.kind, was.target, was.pname)) {
                set_as_program(c);
                from_command_line = true;
            }
        if (from_command_line) continue;
        if (b.eye_coordinates)
            with_modelview(kIdentity, [&] { set_one(was); });
        else
            set_one(was);
    }
    g_before.clear();
    gl.GetError();
}

std::string value_text(const State &st, const float *v) {
    const ParamInfo &p = *st.info;
    auto shortest = [](float f) {  // the shortest decimal that reads back as this float
        char buf[32];
        for (int digits = 1; digits <= 9; digits++) {
            std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
            if (std::strtof(buf, nullptr) == f) break;
        }
        return std::string(buf);
    };
    if (p.kind == ParamKind::Capability) return v[0] != 0 ? "on" : "off";
    if (p.kind == ParamKind::ShadeModel) return v[0] == GL_FLAT ? "GL_FLAT" : "GL_SMOOTH";
    if (p.pname == GL_LIGHT_MODEL_COLOR_CONTROL)
        return v[0] == GL_SEPARATE_SPECULAR_COLOR ? "GL_SEPARATE_SPECULAR_COLOR" : "GL_SINGLE_COLOR";
    std::string out;
    for (int k = 0; k < state_components(st); k++) out += (k ? "," : "") + shortest(v[k]);
    return out;
}

std::string set_command_line() {
    std::string out;
    for (const State &st : used_states()) {
        for (const Setting &s : g_settings)
            if (same_state(s, st.info->kind, st.target, st.info->pname))
                out += std::string(out.empty() ? "" : " ") + "--set " + state_name(st) + "=" + value_text(st, s.v);
    }
    return out;
}

}  // namespace ll
