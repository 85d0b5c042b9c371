// Warnings a teaching assistant would give, each once, from what
// the program's GL calls say (dispatch.cpp hands them here; lightlab never
// queries GL for them, since a query can change when Mesa draws):
//   - a lit draw with GL_LIGHTING enabled and no light enabled;
//   - a lit draw when no normal was ever given (every vertex has (0, 0, 1));
//   - a lit draw under a modelview glScale changed, with neither
//     GL_NORMALIZE nor GL_RESCALE_NORMAL enabled (the normals scale too).
// The state is followed as GL keeps it: glEnable/glDisable, glMatrixMode,
// glLoadIdentity, glLoadMatrix, glPushMatrix/glPopMatrix of the modelview,
// glPushAttrib/glPopAttrib of the enables; commands compiled into a display
// list with GL_COMPILE change nothing. What a glCallList does is not
// followed: after the first one, the state warnings stop (they could be wrong).
#include "gl_warnings.h"
#include "base/errors.h"

#include <utility>
#include <vector>

namespace ll {

namespace {

struct Enables {
    bool lighting = false, normalize = false, rescale = false;
    unsigned lights = 0;  // bit i: GL_LIGHTi
};

struct TaState {
    Enables on;
    std::vector<std::pair<GLbitfield, Enables>> attrib_stack;
    GLenum matrix_mode = GL_MODELVIEW;
    bool scaled = false;  // the modelview has a glScale in it (not 1, 1, 1)
    std::vector<bool> scaled_stack;
    bool compiling = false;     // inside glNewList(..., GL_COMPILE)
    bool lists_called = false;  // a glCallList ran: the state is no longer known
    bool normal_given = false;
    bool said_no_light = false, said_no_normal = false, said_scale = false;
};

TaState &ta() {
    static TaState &s = *new TaState;
    return s;
}

}  // namespace

void ta_enable(GLenum cap, bool on) {
    TaState &s = ta();
    if (s.compiling) return;
    if (cap == GL_LIGHTING) s.on.lighting = on;
    else if (cap == GL_NORMALIZE) s.on.normalize = on;
    else if (cap == GL_RESCALE_NORMAL) s.on.rescale = on;
    else if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + 8) {
        const unsigned bit = 1u << (cap - GL_LIGHT0);
        s.on.lights = on ? (s.on.lights | bit) : (s.on.lights & ~bit);
    }
}

void ta_normal_given() { ta().normal_given = true; }

void ta_matrix_mode(GLenum mode) {
    if (!ta().compiling) ta().matrix_mode = mode;
}

void ta_load() {
    TaState &s = ta();
    if (s.compiling || s.matrix_mode != GL_MODELVIEW) return;
    s.scaled = false;  // glLoadIdentity, or a matrix of the program's own: assume no scale
}

void ta_scale(double x, double y, double z) {
    TaState &s = ta();
    if (s.compiling || s.matrix_mode != GL_MODELVIEW) return;
    if (x != 1.0 || y != 1.0 || z != 1.0) s.scaled = true;
}

void ta_push_matrix() {
    TaState &s = ta();
    if (!s.compiling && s.matrix_mode == GL_MODELVIEW) s.scaled_stack.push_back(s.scaled);
}

void ta_pop_matrix() {
    TaState &s = ta();
    if (s.compiling || s.matrix_mode != GL_MODELVIEW || s.scaled_stack.empty()) return;
    s.scaled = s.scaled_stack.back();
    s.scaled_stack.pop_back();
}

void ta_push_attrib(GLbitfield mask) {
    if (!ta().compiling) ta().attrib_stack.push_back({mask, ta().on});
}

void ta_pop_attrib() {
    TaState &s = ta();
    if (s.compiling || s.attrib_stack.empty()) return;
    const auto [mask, saved] = s.attrib_stack.back();
    s.attrib_stack.pop_back();
    if (mask & (GL_ENABLE_BIT | GL_LIGHTING_BIT)) {
        s.on.lighting = saved.lighting;
        s.on.lights = saved.lights;
    }
    if (mask & (GL_ENABLE_BIT | GL_TRANSFORM_BIT)) {
        s.on.normalize = saved.normalize;
        s.on.rescale = saved.rescale;
    }
}

void ta_new_list(GLenum mode) { ta().compiling = mode == GL_COMPILE; }
void ta_end_list() { ta().compiling = false; }
void ta_call_list() {
    if (!ta().compiling) ta().lists_called = true;
}

void ta_draw(bool gives_normals) {
    TaState &s = ta();
    if (gives_normals) s.normal_given = true;
    if (s.compiling || !s.on.lighting) return;
    if (!s.lists_called && s.on.lights == 0 && !s.said_no_light) {
        s.said_no_light = true;
        warning("GL_LIGHTING is enabled with no light enabled: a lit surface is only its emission and the "
                "global ambient, dark (glEnable(GL_LIGHT0)?)");
    }
    if (!s.normal_given && !s.said_no_normal) {
        s.said_no_normal = true;
        warning("a lit draw with no normal ever given (glNormal, a normal array or a GLUT solid): every "
                "vertex has the normal (0, 0, 1), so the surface is lit as if it faced +z");
    }
    if (!s.lists_called && s.scaled && !s.on.normalize && !s.on.rescale && !s.said_scale) {
        s.said_scale = true;
        warning("a lit draw under a modelview glScale changed, with neither GL_NORMALIZE nor "
                "GL_RESCALE_NORMAL enabled: the normals are scaled too, so the lighting comes out too bright or "
                "too dark (glEnable(GL_NORMALIZE))");
    }
}

}  // namespace ll
