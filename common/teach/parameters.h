// The GL state a student can name: one table (docs/ARCHITECTURE.md, "Names of
// parameters") that `--set`, and after it the window's parameter panel, the
// sweeps' axes and --explain's labels, all read. A name follows the GL call
// on the slide: GL_LIGHT1.GL_SPOT_CUTOFF is glLightf(GL_LIGHT1,
// GL_SPOT_CUTOFF, ...), GL_FRONT.GL_SHININESS is glMaterialf(GL_FRONT,
// GL_SHININESS, ...), GL_SHADE_MODEL is glShadeModel, GL_LIGHT2 is
// glEnable/glDisable(GL_LIGHT2).
#pragma once

#include <lightlab/glut.h>

#include <string>
#include <vector>

namespace ll {

enum class ParamKind {
    Light,       // glLight*(GL_LIGHTi, pname, ...)
    Material,    // glMaterial*(face, pname, ...)
    LightModel,  // glLightModel*(pname, ...)
    ShadeModel,  // glShadeModel(mode)
    Capability,  // glEnable / glDisable(cap)
};

struct ParamInfo {
    ParamKind kind;
    GLenum pname;        // the glLight/glMaterial/glLightModel pname, or the capability
    const char *name;    // GL's name: "GL_SPOT_CUTOFF"
    int components;      // how many numbers the value has; 0: one of `choices`
    double lo, hi;       // each number's range (GL 2.1 Table 2.8's and §2.14.1's)
    const char *symbol;  // the slide's symbol, UTF-8 ("θ_l"), or ""
    const char *what;    // in a few words
};

// GL_LIGHT0 to GL_LIGHT7: GL 2.1 requires at least 8 lights, Mesa gives 8
// (GL_MAX_LIGHTS), and so does the reference.
constexpr int kParameterLights = 8;

// Every parameter, by family. Capabilities include GL_LIGHT0..GL_LIGHT7.
const std::vector<ParamInfo> &parameter_table();

// One value set for one piece of GL state: a --set after its name is
// resolved (GL_FRONT_AND_BACK and GL_AMBIENT_AND_DIFFUSE become two).
struct Setting {
    ParamKind kind;
    GLenum target;  // GL_LIGHTi for a light, GL_FRONT or GL_BACK for a material
    GLenum pname;   // the pname, the capability, or 0 for GL_SHADE_MODEL
    int n;          // numbers in v
    float v[4];
};

// `text` is NAME=VALUE as given to --set. Names are case-insensitive and
// their GL_ prefixes optional (light1.spot_cutoff=30). Throws
// Error(kUsageError), naming the valid names or range.
std::vector<Setting> parse_setting(const std::string &text);

// The table's entry of a setting (its symbol, range), or nullptr.
const ParamInfo *param_info(const Setting &s);

// The settings of all --set options, in order (a later one wins).
void set_overrides(std::vector<Setting> settings);
bool overrides_active();

// Sets every override now: once, right after the GL context is made, so
// that state the program never sets is overridden too.
void apply_overrides();

// After each of the program's own calls that set state of the table
// (dispatch.cpp): the state is now one the program uses (the panel lists
// it), and its override, if there is one, is set again so the program's
// value never stays. In a display list being compiled the override is
// compiled after the program's call, so the list sets it too. `values`:
// what the program gave glLightfv (its position and spot direction are
// kept with the modelview, when record_given_values is on), or nullptr.
void override_after_light(GLenum light, GLenum pname, const float *values);
void override_after_material(GLenum face, GLenum pname);
void override_after_light_model(GLenum pname);
void override_after_shade_model();
void override_after_capability(GLenum cap);
// In a window (the panel's): keep what the program gave as positions.
void record_given_values(bool on);

// ---- the window's parameter panel (panel.cpp) reads these.
struct State {
    const ParamInfo *info;
    GLenum target;  // GL_LIGHTi, GL_FRONT or GL_BACK; 0 for the others
};
// The states the program set, or --set, in the table's order.
std::vector<State> used_states();
std::string state_name(const State &st);  // "GL_LIGHT0.GL_DIFFUSE"
int state_components(const State &st);
// Its value now: the override, else a position or spot direction as the
// program gave it, else GL's.
void state_value(const State &st, float v[4]);
// "1,0.5,0,1", "GL_SMOOTH", "on": as --set takes it, each number the
// shortest decimal that reads back as the same float.
std::string value_text(const State &st, const float *v);
// A change from the panel: an override like --set's, set at once (a
// position through the modelview of the program's own call).
void panel_set(const State &st, const float v[4]);
// Back to the state before the panel's first change (the --set options kept).
void panel_reset();
// "--set A=... --set B=...": every override now, in the table's order.
std::string set_command_line();

}  // namespace ll
