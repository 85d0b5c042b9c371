// lightlab-fuzz [--seeds FIRST-LAST | N] [--out DIR] [--backend osmesa|egl] [--errors]
//               [--reference mesa|spec]
//
// Differential fuzzing: for each seed, a random GL program within lightlab's
// GL (a scene of solids and glBegin/glEnd primitives under random lights,
// materials, transforms and states; the values on a 1/64 grid, so that C and
// the player read them alike) runs on the reference and on Mesa (fuzz-player,
// 128x128), and the two images must be the same, pixel for pixel. A seed that
// differs is shrunk (calls are dropped, a glBegin/glEnd block at once or a
// call inside one, while the images still differ) to a minimal program,
// written as a C lightlab program next to the images in DIR/seed-N/.
//
// --errors: the same programs with invalid calls put in (invalid_calls), each
// followed by glGetError, and the state read back (calls.h, "state"): the
// glGetError answers and the state must also be the same as Mesa's, line for
// line. A differing seed is shrunk to DIR/errors-seed-N/repro.c, which prints
// the same lines.
// Prints one line per differing seed, then "N passed, N failed".
// Exit 0 when every seed agrees, 1 otherwise, 2 for usage errors.
#include "calls.h"

#include "../../common/backends/backend.h"
#include "../../common/image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef LIGHTLAB_BIN_DIR
#error "LIGHTLAB_BIN_DIR must be set by CMake"
#endif

namespace {

using fuzz::Call;

// ---- the generator -----------------------------------------------------------
class Gen {
public:
    explicit Gen(unsigned seed) : rng_(seed) {}
    unsigned pick(unsigned n) { return static_cast<unsigned>(rng_() % n); }
    bool chance(int percent) { return pick(100) < static_cast<unsigned>(percent); }
    // A value on the 1/64 grid in [lo, hi]: exact in float, double and decimal.
    std::string num(double lo, double hi) {
        const long steps = std::lround((hi - lo) * 64);
        const double v = lo + static_cast<double>(pick(static_cast<unsigned>(steps + 1))) / 64.0;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", v);
        return buf;
    }
    std::string integer(int lo, int hi) { return std::to_string(lo + static_cast<int>(pick(hi - lo + 1))); }
    template <typename T>
    const T &one_of(const std::vector<T> &v) { return v[pick(static_cast<unsigned>(v.size()))]; }

private:
    std::mt19937 rng_;
};

// Besides the solids and primitives: GLU's quadrics under random settings
// and glRect, from a stream of their own, so that the rest of each seed's
// program is what it was before they came (the seeds stay comparable).
void extra_object(Gen &g, std::vector<Call> &p) {
    if (!g.chance(25)) return;
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    add("glPushMatrix");
    add("glTranslatef", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
    if (g.chance(60)) add("glRotatef", {g.num(-180, 180), g.num(-1, 1), g.num(-1, 1), g.num(0.25, 1)});
    if (g.pick(5) == 0) {
        add("glRectf", {g.num(-1, 0), g.num(-1, 0), g.num(0, 1), g.num(0, 1)});
    } else {
        if (g.chance(50))
            add("gluQuadricDrawStyle", {g.one_of<std::string>({"GLU_FILL", "GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT"})});
        if (g.chance(40)) add("gluQuadricNormals", {g.one_of<std::string>({"GLU_SMOOTH", "GLU_FLAT", "GLU_NONE"})});
        if (g.chance(25)) add("gluQuadricOrientation", {g.one_of<std::string>({"GLU_OUTSIDE", "GLU_INSIDE"})});
        if (g.chance(25)) add("gluQuadricTexture", {g.integer(0, 1)});
        switch (g.pick(4)) {
        case 0: add("gluSphere", {g.num(0.25, 1), g.integer(3, 24), g.integer(2, 16)}); break;
        case 1: add("gluCylinder", {g.num(0, 1), g.num(0, 1), g.num(0.25, 1.5), g.integer(3, 24), g.integer(1, 6)}); break;
        case 2: add("gluDisk", {g.num(0, 0.5), g.num(0.5, 1.25), g.integer(3, 24), g.integer(1, 4)}); break;
        default:
            add("gluPartialDisk", {g.num(0, 0.5), g.num(0.5, 1.25), g.integer(3, 24), g.integer(1, 4), g.num(-180, 180),
                                   g.num(-400, 400)});
        }
    }
    add("glPopMatrix");
}

// Around an object, from a third stream of its own: per-fragment state a
// glPushAttrib saves and the glPopAttrib after the object restores (the
// scissor and alpha tests, polygon mode, a light's colour, lighting off),
// so the objects after it must look as if nothing had changed; and a user
// clip plane, given in the object's frame before its own transformations. Returns
// whether it pushed (the caller pops after the object).
bool fragment_state(Gen &g, std::vector<Call> &p) {
    if (!g.chance(20)) return false;
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    const GLbitfield masks[] = {GL_ENABLE_BIT, GL_ENABLE_BIT | GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT,
                                GL_POLYGON_BIT | GL_LIGHTING_BIT | GL_ENABLE_BIT, GL_ALL_ATTRIB_BITS};
    GLbitfield mask = masks[g.pick(4)];
    const size_t push = p.size();
    add("glPushAttrib", {std::to_string(mask)});
    if (g.chance(50)) {
        add("glEnable", {"GL_SCISSOR_TEST"});
        add("glScissor", {g.integer(0, 96), g.integer(0, 96), g.integer(0, 128), g.integer(0, 128)});
    }
    if (g.chance(50)) {
        add("glEnable", {"GL_ALPHA_TEST"});
        add("glAlphaFunc", {g.one_of<std::string>({"GL_GREATER", "GL_LESS", "GL_GEQUAL", "GL_NOTEQUAL"}), g.num(0, 1)});
    }
    // A polygon mode is always popped with the rest (GL_POLYGON_BIT); an
    // offset then applies to filled polygons, lines or points.
    const bool mode = g.chance(30);
    if (mode) {
        add("glPolygonMode", {g.one_of<std::string>({"GL_FRONT", "GL_FRONT_AND_BACK"}),
                              g.one_of<std::string>({"GL_POINT", "GL_FILL", "GL_LINE"})});
        mask |= GL_POLYGON_BIT;
        p[push].args[0] = std::to_string(mask);
    }
    if (g.chance(30)) add("glLightfv", {"GL_LIGHT0", "GL_DIFFUSE", g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
    if (g.chance(20)) add("glDisable", {"GL_LIGHTING"});
    if (g.chance(25)) add("glPointSize", {g.num(1, 9)});
    if (g.chance(25)) add("glLineWidth", {g.num(1, 6)});
    if (g.chance(25)) {
        add("glEnable", {g.one_of<std::string>({"GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                                                "GL_POLYGON_OFFSET_POINT"})});
        add("glPolygonOffset", {g.num(-4, 4), g.num(-8, 8)});
    }
    if (g.chance(30)) {
        const std::string plane = g.one_of<std::string>({"GL_CLIP_PLANE0", "GL_CLIP_PLANE1"});
        add("glClipPlane", {plane, g.num(-1, 1), g.num(-1, 1), g.num(-1, 1), g.num(-0.5, 0.5)});
        add("glEnable", {plane});
    }
    return true;
}

// Fog over the whole scene, from a fourth stream of its own: a mode, its
// parameters (linear fog's start and end around the eye distances the
// scenes have, now and then equal), and a colour.
void fog_state(Gen &g, std::vector<Call> &p) {
    if (!g.chance(30)) return;
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    add("glEnable", {"GL_FOG"});
    const std::string mode = g.one_of<std::string>({"GL_LINEAR", "GL_EXP", "GL_EXP2"});
    add("glFogi", {"GL_FOG_MODE", mode});
    if (mode == "GL_LINEAR") {
        const std::string start = g.num(0, 5);
        add("glFogf", {"GL_FOG_START", start});
        add("glFogf", {"GL_FOG_END", g.chance(10) ? start : g.num(3, 12)});
    } else {
        add("glFogf", {"GL_FOG_DENSITY", g.num(0, 0.8)});
    }
    add("glFogfv", {"GL_FOG_COLOR", g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
}

std::vector<Call> generate(unsigned seed) {
    Gen g(seed), extra(seed * 2654435761u + 12345u), fragment(seed * 40503u + 977u), fog(seed * 69069u + 1u);
    std::vector<Call> p;
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    const std::string grey = g.num(0, 1);
    add("glClearColor", {grey, g.num(0, 1), g.num(0, 1), "1"});
    add("glClear");
    add("glMatrixMode", {"GL_PROJECTION"});
    add("glLoadIdentity");
    const unsigned projection = g.pick(3);
    if (projection == 0) add("glOrtho", {"-2", "2", "-2", "2", "-5", "5"});
    if (projection == 1) add("glFrustum", {"-1", "1", "-1", "1", g.num(1, 2), "20"});
    if (projection == 2) add("gluPerspective", {g.num(30, 70), "1", g.num(0.5, 2), "20"});
    add("glMatrixMode", {"GL_MODELVIEW"});
    add("glLoadIdentity");
    if (projection != 0 || g.chance(30))
        add("gluLookAt", {g.num(-3, 3), g.num(-3, 3), g.num(3, 6), g.num(-0.5, 0.5), g.num(-0.5, 0.5), "0", "0", "1", "0"});

    if (g.chance(70)) add("glEnable", {"GL_DEPTH_TEST"});
    if (g.chance(25)) add("glShadeModel", {"GL_FLAT"});
    if (g.chance(30)) add("glEnable", {"GL_NORMALIZE"});
    if (g.chance(15)) {
        add("glEnable", {"GL_CULL_FACE"});
        add("glCullFace", {g.one_of<std::string>({"GL_FRONT", "GL_BACK"})});
        if (g.chance(50)) add("glFrontFace", {"GL_CW"});
    }
    if (g.chance(20)) {
        add("glEnable", {"GL_BLEND"});
        add("glBlendFunc", {g.one_of<std::string>({"GL_SRC_ALPHA", "GL_ONE", "GL_ZERO"}),
                            g.one_of<std::string>({"GL_ONE_MINUS_SRC_ALPHA", "GL_ONE", "GL_ZERO"})});
    }
    const bool lighting = g.chance(85);
    if (lighting) {
        add("glEnable", {"GL_LIGHTING"});
        if (g.chance(50)) add("glLightModelfv", {"GL_LIGHT_MODEL_AMBIENT", g.num(0, 0.5), g.num(0, 0.5), g.num(0, 0.5), "1"});
        if (g.chance(30)) add("glLightModeli", {"GL_LIGHT_MODEL_LOCAL_VIEWER", "1"});
        if (g.chance(20)) add("glLightModeli", {"GL_LIGHT_MODEL_TWO_SIDE", "1"});
        const unsigned lights = 1 + g.pick(3);
        for (unsigned l = 0; l < lights; l++) {
            const std::string L = "GL_LIGHT" + std::to_string(l);
            add("glEnable", {L});
            add("glLightfv", {L, "GL_POSITION", g.num(-4, 4), g.num(-4, 4), g.num(-4, 4), g.chance(40) ? "0" : "1"});
            for (const char *term : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"})
                if (g.chance(term[3] == 'D' ? 90 : 50))
                    add("glLightfv", {L, term, g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
            if (g.chance(30)) {
                add("glLightfv", {L, "GL_SPOT_DIRECTION", g.num(-1, 1), g.num(-1, 1), g.num(-1, 1)});
                add("glLightf", {L, "GL_SPOT_CUTOFF", g.chance(15) ? "180" : g.num(5, 90)});
                add("glLightf", {L, "GL_SPOT_EXPONENT", g.num(0, 64)});
            }
            if (g.chance(30)) {
                add("glLightf", {L, "GL_CONSTANT_ATTENUATION", g.num(0.5, 2)});
                add("glLightf", {L, "GL_LINEAR_ATTENUATION", g.num(0, 1)});
                add("glLightf", {L, "GL_QUADRATIC_ATTENUATION", g.num(0, 0.5)});
            }
        }
    }
    fog_state(fog, p);
    const unsigned objects = 1 + g.pick(4);
    for (unsigned o = 0; o < objects; o++) {
        const bool pushed = fragment_state(fragment, p);
        add("glPushMatrix");
        add("glTranslatef", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
        if (g.chance(60)) add("glRotatef", {g.num(-180, 180), g.num(-1, 1), g.num(-1, 1), g.num(0.25, 1)});
        if (g.chance(30)) add("glScalef", {g.num(0.5, 1.5), g.num(0.5, 1.5), g.num(0.5, 1.5)});
        if (lighting) {
            const std::string face = g.one_of<std::string>({"GL_FRONT", "GL_FRONT_AND_BACK", "GL_BACK"});
            for (const char *term : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"})
                if (g.chance(term[3] == 'D' ? 80 : term[3] == 'E' ? 20 : 50))
                    add("glMaterialfv", {face, term, g.num(0, 1), g.num(0, 1), g.num(0, 1), g.chance(80) ? "1" : g.num(0, 1)});
            if (g.chance(60)) add("glMaterialf", {face, "GL_SHININESS", g.num(0, 128)});
            if (g.chance(15)) {
                add("glColorMaterial", {face, g.one_of<std::string>({"GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE", "GL_EMISSION"})});
                add("glEnable", {"GL_COLOR_MATERIAL"});
                add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
            }
        } else {
            add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), g.num(0.25, 1)});
        }
        switch (g.pick(5)) {
        case 0: add("glutSolidSphere", {g.num(0.25, 1), g.integer(3, 24), g.integer(2, 24)}); break;
        case 1: add("glutSolidCube", {g.num(0.25, 1.5)}); break;
        case 2: add("glutSolidCone", {g.num(0.25, 1), g.num(0.25, 1.5), g.integer(3, 24), g.integer(1, 8)}); break;
        case 3: add("glutSolidTorus", {g.num(0.1, 0.4), g.num(0.5, 1), g.integer(3, 16), g.integer(3, 16)}); break;
        default: {
            const std::string mode = g.one_of<std::string>({"GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN",
                                                            "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON", "GL_LINES",
                                                            "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_POINTS"});
            add("glBegin", {mode});
            const unsigned n = 3 + g.pick(10);
            for (unsigned k = 0; k < n; k++) {
                if (g.chance(80)) add("glNormal3f", {g.num(-1, 1), g.num(-1, 1), g.num(-1, 1)});
                if (g.chance(40)) add("glColor4f", {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"});
                add("glVertex3f", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
            }
            add("glEnd");
        }
        }
        add("glPopMatrix");
        if (pushed) add("glPopAttrib");
        if (lighting && g.chance(30)) add("glDisable", {"GL_COLOR_MATERIAL"});
        extra_object(extra, p);
    }
    return p;
}

// ---- invalid calls -------------------------------------------------------------
// One erroneous call (a few lines for a stack overflow) of the kinds GL 2.1
// §2.5 and the command descriptions name: an enum a command does not take, a
// value out of its range, a stack pushed past its depth or popped empty,
// glBegin/glEnd out of order. Some are valid calls: put inside glBegin/glEnd
// by the caller, they are INVALID_OPERATION there (§2.6.3).
std::vector<Call> invalid_calls(Gen &g) {
    const std::string L = "GL_LIGHT" + g.integer(0, 2);
    const std::string face = g.one_of<std::string>({"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"});
    const std::string four[] = {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"};
    switch (g.pick(23)) {
    case 0: return {{g.one_of<std::string>({"glEnable", "glDisable"}), {g.one_of<std::string>({"0x4008", "GL_FLAT", "0x7FFF", "GL_AMBIENT"})}}};
    case 1: return {{"glShadeModel", {g.one_of<std::string>({"GL_LIGHTING", "0x1B01", "GL_FRONT"})}}};
    case 2: return {{"glMatrixMode", {g.one_of<std::string>({"GL_LIGHTING", "GL_FLAT", "0x7FFF"})}}};
    case 3: return {{"glLightf", {L, "GL_SPOT_CUTOFF", g.one_of<std::string>({"95", "-1", "90.015625", "180.5", "-180"})}}};
    case 4: return {{"glLightf", {L, "GL_SPOT_EXPONENT", g.one_of<std::string>({"129", "-0.5", "128.015625"})}}};
    case 5: return {{"glLightf", {L, g.one_of<std::string>({"GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"}), "-0.25"}}};
    case 6: return {{"glLightf", {g.one_of<std::string>({"0x4008", "0x3FFF", "GL_LIGHTING"}), "GL_SPOT_CUTOFF", "10"}}};
    case 7: return {{"glLightfv", {L, g.one_of<std::string>({"GL_SHININESS", "GL_EMISSION", "0x7FFF"}), four[0], four[1], four[2], four[3]}}};
    case 8: return {{"glLightfv", {L, g.one_of<std::string>({"GL_SPOT_CUTOFF", "GL_SPOT_EXPONENT", "GL_LINEAR_ATTENUATION"}), "-2", "0", "0", "0"}}};
    case 9:
        // A vector parameter through glLightf: quirk scalar-call-vector-pname.
        // Not through glMaterialf: Mesa 22.3 then reads three floats past
        // its one argument (found here: stack garbage in the state dump), so
        // no implementation can agree with it.
        if (g.chance(30))
            return {{"glLightf", {L, g.one_of<std::string>({"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION"}), g.num(0, 1)}}};
        return {{"glMaterialf", {face, "GL_SHININESS", g.one_of<std::string>({"200", "-1", "128.015625"})}}};
    case 10:
        if (g.chance(50)) return {{"glMaterialfv", {g.one_of<std::string>({"0x7FFF", "GL_LIGHTING"}), "GL_DIFFUSE", four[0], four[1], four[2], four[3]}}};
        return {{"glMaterialfv", {face, g.one_of<std::string>({"GL_SPOT_CUTOFF", "GL_POSITION", "0x7FFF"}), four[0], four[1], four[2], four[3]}}};
    case 11:
        if (g.chance(50)) return {{"glColorMaterial", {g.one_of<std::string>({"GL_LIGHTING", "0x7FFF"}), "GL_DIFFUSE"}}};
        return {{"glColorMaterial", {face, g.one_of<std::string>({"GL_SHININESS", "GL_POSITION", "0x7FFF"})}}};
    case 12:
        if (g.chance(50)) return {{"glBlendFunc", {g.one_of<std::string>({"GL_LESS", "0x7FFF", "GL_FRONT"}), "GL_ONE"}}};
        return {{"glBlendFunc", {"GL_ONE", g.one_of<std::string>({"GL_LESS", "0x7FFF", "GL_FRONT"})}}};
    case 13: {
        const unsigned which = g.pick(3);
        if (which == 0) return {{"glCullFace", {g.one_of<std::string>({"GL_CW", "GL_LIGHTING"})}}};
        if (which == 1) return {{"glFrontFace", {g.one_of<std::string>({"GL_FRONT", "GL_LESS"})}}};
        return {{"glDepthFunc", {g.one_of<std::string>({"GL_ONE", "GL_FRONT", "0x7FFF"})}}};
    }
    // Not GL_POLYGON + 1..4: the adjacency modes of GL 3.2, which Mesa draws
    // and the reference (GL 2.1) stops at, saying so.
    case 14:
        if (g.chance(50)) return {{"glBegin", {g.one_of<std::string>({"0x7FFF", "GL_LIGHTING"})}}};
        return {{"glEnd", {}}};
    case 15: {
        const unsigned which = g.pick(3);
        if (which == 0) return {{"repeat", {g.integer(1, 3), "glPopMatrix"}}};
        if (which == 1) return {{"repeat", {g.integer(32, 34), "glPushMatrix"}}};
        return {{"glMatrixMode", {"GL_PROJECTION"}}, {"repeat", {g.integer(2, 3), g.one_of<std::string>({"glPushMatrix", "glPopMatrix"})}}, {"glMatrixMode", {"GL_MODELVIEW"}}};
    }
    case 16:
        if (g.chance(50)) return {{"glLightModeli", {g.one_of<std::string>({"0x7FFF", "GL_AMBIENT"}), "1"}}};
        return {{"glLightModelfv", {g.one_of<std::string>({"GL_AMBIENT", "GL_LIGHT0"}), four[0], four[1], four[2], four[3]}}};
    case 17: {
        const unsigned which = g.pick(4);
        if (which == 0) return {{"glOrtho", {"1", "1", "-1", "1", "-1", "1"}}};
        if (which == 1) return {{"glOrtho", {"-1", "1", "-1", "1", "2", "2"}}};
        if (which == 2) return {{"glFrustum", {"-1", "1", "-1", "1", g.one_of<std::string>({"0", "-1"}), "10"}}};
        return {{"glFrustum", {"-1", "1", "-1", "1", "5", "5"}}};
    }
    case 18: return {{"glViewport", {"0", "0", g.one_of<std::string>({"-1", "128"}), g.one_of<std::string>({"-1", "128"})}}};
    case 19: return {{g.one_of<std::string>({"glLineWidth", "glPointSize"}), {g.one_of<std::string>({"0", "-1"})}}};
    case 20: {  // valid here, an error inside glBegin/glEnd
        const unsigned which = g.pick(4);
        if (which == 0) return {{"glEnable", {"GL_LIGHTING"}}};
        if (which == 1) return {{"glShadeModel", {"GL_SMOOTH"}}};
        if (which == 2) return {{"glLightModeli", {"GL_LIGHT_MODEL_TWO_SIDE", "1"}}};
        return {{"glPushMatrix", {}}};
    }
    case 21: {  // the per-fragment state and the attribute stack
        // Not glPopAttrib or glPushAttrib: an unbalanced stack would carry
        // an object's per-fragment state past its pop (conformance.push-attrib
        // checks the stack's errors).
        switch (g.pick(5)) {
        case 0: return {{"glScissor", {"0", "0", g.one_of<std::string>({"-1", "64"}), g.one_of<std::string>({"-3", "64"})}}};
        case 1: return {{"glAlphaFunc", {g.one_of<std::string>({"GL_FRONT", "0x7FFF", "GL_LIGHTING"}), "0.5"}}};
        case 2: return {{"glPolygonMode", {g.one_of<std::string>({"GL_LIGHTING", "GL_FRONT"}), g.one_of<std::string>({"GL_FILL", "0x7FFF"})}}};
        case 3: return {{"glClipPlane", {g.one_of<std::string>({"0x3008", "GL_LIGHTING"}), "1", "0", "0", "0"}}};
        default: return {{"glPolygonOffset", {"1", "1"}}};  // an error only inside glBegin/glEnd
        }
    }
    default: return {{"glGetError", {}}};  // inside glBegin/glEnd, an error itself
    }
}

// The program of seed, with invalid calls put in at random places (after the
// first glClear), each followed by glGetError; the state read back once in
// the middle and at the end. The random stream is the seed's own second one,
// so the program around the errors is exactly generate(seed).
std::vector<Call> generate_with_errors(unsigned seed) {
    std::vector<Call> p = generate(seed);
    Gen g(seed ^ 0x9E3779B9u);
    const unsigned errors = 1 + g.pick(6);
    for (unsigned k = 0; k < errors; k++) {
        const size_t at = 2 + g.pick(static_cast<unsigned>(p.size() - 1));
        std::vector<Call> put = invalid_calls(g);
        put.push_back({"glGetError", {}});
        p.insert(p.begin() + static_cast<long>(at), put.begin(), put.end());
    }
    p.insert(p.begin() + static_cast<long>(2 + g.pick(static_cast<unsigned>(p.size() - 1))), Call{"state", {}});
    p.push_back({"glGetError", {}});
    p.push_back({"state", {}});
    return p;
}

// ---- running both sides ------------------------------------------------------
std::string g_out, g_backend = ll::default_mesa_backend(), g_reference = "mesa";  // --reference: the reference's mode
std::string g_shading = "gouraud";  // --shading: both sides' (phong: Mesa's GLSL program against light_vertex)
bool g_errors = false;  // --errors
std::map<std::string, long> g_answers;  // glGetError's answers on Mesa, counted: the fuzzing is not vacuous

// Runs argv; its standard output goes to the file out (its errors nowhere).
int run(const std::vector<std::string> &argv, const std::string &out) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = open("/dev/null", O_WRONLY);
        const int log = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        dup2(log >= 0 ? log : null, 1);
        dup2(null, 2);
        std::vector<char *> args;
        for (const auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void write_calls(const std::vector<Call> &calls, const std::string &path) {
    std::ofstream f(path);
    for (const Call &c : calls) f << fuzz::format_call(c) << "\n";
}

struct Outcome {
    enum Kind { kSame, kExit, kLog, kPixels } kind = kSame;
    bool differs = false;
    long long pixels = 0;
    int max_lsb = 0, x = 0, y = 0;
    std::string why;  // a side that failed to run, or the first log line that differs
};

std::vector<std::string> read_lines(const std::string &path) {
    std::ifstream f(path);
    std::vector<std::string> lines;
    for (std::string l; std::getline(f, l);) lines.push_back(l);
    return lines;
}

// How many lines of the log a call prints (glGetError one, state one a query).
size_t log_lines(const Call &c) {
    if (c.name == "glGetError") return 1;
    if (c.name == "state") return fuzz::state_queries().size();
    if (c.name == "repeat" && c.args.size() >= 2)
        return static_cast<size_t>(std::atoi(c.args[0].c_str())) * log_lines({c.args[1], {}});
    return 0;
}

// "after glLightf GL_LIGHT0 GL_SPOT_CUTOFF 95 (call 12)": the call that
// printed log line `line`, and the last call before it that is not a query.
std::string where(const std::vector<Call> &calls, size_t line) {
    size_t printed = 0;
    for (size_t i = 0; i < calls.size(); i++) {
        printed += log_lines(calls[i]);
        if (printed > line) {
            size_t j = i;
            while (j > 0 && log_lines(calls[j]) > 0) j--;
            return "after `" + fuzz::format_call(calls[j]) + "` (call " + std::to_string(j + 1) + ")";
        }
    }
    return "at the end";
}

Outcome compare(const std::vector<Call> &calls, const std::string &dir) {
    Outcome o;
    const std::string file = dir + "/calls.txt", mesa = dir + "/mesa.png", ref = dir + "/reference.png";
    const std::string mesa_log = dir + "/mesa.log", ref_log = dir + "/reference.log";
    write_calls(calls, file);
    const std::string player = std::string(LIGHTLAB_BIN_DIR) + "/fuzz-player";
    const int a = run({player, file, "--backend", g_backend, "--shading", g_shading, "--output", mesa}, mesa_log);
    const int b = run({player, file, "--backend", "reference", "--reference", g_reference, "--shading", g_shading,
                       "--output", ref},
                      ref_log);
    if (a != 0 || b != 0) {
        o.differs = a != b;
        if (o.differs) o.kind = Outcome::kExit;
        o.why = "exit " + std::to_string(a) + " on " + g_backend + ", " + std::to_string(b) + " on the reference";
        return o;
    }
    const std::vector<std::string> la = read_lines(mesa_log), lb = read_lines(ref_log);
    for (const std::string &l : la)
        if (l.compare(0, 13, "glGetError = ") == 0) g_answers[l.substr(13)]++;
    for (size_t i = 0; i < std::max(la.size(), lb.size()); i++) {
        const std::string sa = i < la.size() ? la[i] : "(nothing)", sb = i < lb.size() ? lb[i] : "(nothing)";
        if (sa == sb) continue;
        o.differs = true;
        o.kind = Outcome::kLog;
        o.why = "log line " + std::to_string(i + 1) + " " + where(calls, i) + ": `" + sa + "` on " + g_backend +
                ", `" + sb + "` on the reference";
        return o;
    }
    ll::Image ia, ib;
    const std::string ea = ll::read_png(mesa, &ia), eb = ll::read_png(ref, &ib);
    if (!ea.empty() || !eb.empty()) {
        o.differs = true;
        o.why = ea + eb;
        return o;
    }
    for (size_t i = 0; i < ia.rgb.size(); i += 3) {
        int worst = 0;
        for (int k = 0; k < 3; k++) worst = std::max(worst, std::abs(ia.rgb[i + k] - ib.rgb[i + k]));
        if (!worst) continue;
        o.pixels++;
        if (worst > o.max_lsb) {
            o.max_lsb = worst;
            o.x = static_cast<int>((i / 3) % ia.width);
            o.y = static_cast<int>((i / 3) / ia.width);
        }
    }
    o.differs = o.pixels > 0;
    if (o.differs) o.kind = Outcome::kPixels;
    return o;
}

// The units dropped while shrinking: each line, with a glBegin..glEnd block
// also dropped whole. Tried from the last, repeated while anything goes.
// The shrunk program differs in the same way (exit status, log, pixels) as
// the original, so that shrinking cannot wander off to another difference.
std::vector<Call> shrink(std::vector<Call> calls, Outcome::Kind kind, const std::string &dir) {
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t i = calls.size(); i-- > 0;) {
            size_t end = i + 1;
            if (calls[i].name == "glBegin")
                while (end < calls.size() && calls[end - 1].name != "glEnd") end++;
            if (calls[i].name == "glEnd") continue;  // goes with its glBegin
            std::vector<Call> fewer(calls.begin(), calls.begin() + static_cast<long>(i));
            fewer.insert(fewer.end(), calls.begin() + static_cast<long>(end), calls.end());
            if (compare(fewer, dir).kind == kind) {
                calls = std::move(fewer);
                changed = true;
            }
        }
    }
    return calls;
}

void write_repro(const std::vector<Call> &calls, unsigned seed, const Outcome &o, const std::string &path) {
    bool prints = false, dumps = false, quadric = false;
    for (const Call &c : calls) {
        quadric = quadric || fuzz::uses_quadric(c);
        prints = prints || log_lines(c) > 0;
        dumps = dumps || c.name == "state" || (c.name == "repeat" && c.args.size() > 1 && c.args[1] == "state");
    }
    std::ofstream f(path);
    f << "/*\n * lightlab-fuzz " << (g_errors ? "--errors " : "") << "seed " << seed << ", shrunk: the reference and "
      << g_backend << " (llvmpipe) differ";
    if (o.kind == Outcome::kPixels)
        f << " on " << o.pixels << " pixels,\n * by up to " << o.max_lsb << " LSB at (" << o.x << "," << o.y
          << ") of 128x128 (image coordinates, top row 0).\n";
    else
        f << ":\n *   " << o.why << "\n";
    f << " * Build it as a lightlab program; compare with\n"
      << " *   PROGRAM --backend reference --compare " << g_backend << "\n";
    if (prints) f << " * and its output with that of PROGRAM --backend " << g_backend << "\n";
    f << " */\n#include <lightlab/glut.h>\n" << (prints ? "#include <stdio.h>\n" : "") << "\n";
    if (dumps) f << fuzz::state_c_function() << "\n";
    f << "void display(void)\n{\n";
    if (quadric) f << "    GLUquadric *q = gluNewQuadric();\n";
    for (const Call &c : calls) f << "    " << fuzz::c_statement(c) << "\n";
    if (quadric) f << "    gluDeleteQuadric(q);\n";
    f << "    glutSwapBuffers();\n}\n\nint main(int argc, char **argv)\n{\n"
      << "    glutInit(&argc, argv);\n    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);\n"
      << "    glutInitWindowSize(128, 128);\n    glutCreateWindow(\"fuzz " << seed << "\");\n"
      << "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n";
}

}  // namespace

int main(int argc, char **argv) {
    // Which Mesa's quirks the reference copies: asked of Mesa once here
    // (LIGHTLAB_MESA_VERSION then tells every player), not once a seed.
    ll::resolve_reference_target("mesa", true);
    unsigned first = 1, last = 100;
    g_out = "fuzz";
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "lightlab-fuzz: %s: missing its value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--seeds") {
            const std::string v = value();
            const size_t dash = v.find('-');
            char *end = nullptr;
            if (dash == std::string::npos) {
                first = 1;
                last = static_cast<unsigned>(std::strtoul(v.c_str(), &end, 10));
            } else {
                first = static_cast<unsigned>(std::strtoul(v.substr(0, dash).c_str(), &end, 10));
                last = static_cast<unsigned>(std::strtoul(v.substr(dash + 1).c_str(), &end, 10));
            }
            if (!end || *end || first < 1 || last < first) {
                std::fprintf(stderr, "lightlab-fuzz: --seeds %s: not N or FIRST-LAST (from 1)\n", v.c_str());
                return 2;
            }
        } else if (a == "--out") {
            g_out = value();
        } else if (a == "--backend") {
            g_backend = value();
            if (g_backend != "osmesa" && g_backend != "egl") {
                std::fprintf(stderr, "lightlab-fuzz: --backend %s: osmesa or egl\n", g_backend.c_str());
                return 2;
            }
        } else if (a == "--errors") {
            g_errors = true;
        } else if (a == "--reference") {
            // spec: the reference without its Mesa quirks, which then must
            // differ wherever a program meets one (the fuzzer's own test).
            g_reference = value();
            if (g_reference != "mesa" && g_reference != "spec" && g_reference.rfind("mesa-", 0) != 0) {
                std::fprintf(stderr, "lightlab-fuzz: --reference %s: mesa, mesa-X.Y or spec\n", g_reference.c_str());
                return 2;
            }
        } else if (a == "--shading") {
            g_shading = value();
            if (g_shading != "gouraud" && g_shading != "phong") {
                std::fprintf(stderr, "lightlab-fuzz: --shading %s: gouraud or phong\n", g_shading.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr,
                         "usage: lightlab-fuzz [--seeds N|FIRST-LAST] [--out DIR] [--backend osmesa|egl] [--errors] "
                         "[--reference mesa|spec] [--shading gouraud|phong]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    mkdir(g_out.c_str(), 0777);
    const std::string work = g_out + "/work";
    mkdir(work.c_str(), 0777);
    int passed = 0, failed = 0, not_run = 0;
    for (unsigned seed = first; seed <= last; seed++) {
        const std::vector<Call> calls = g_errors ? generate_with_errors(seed) : generate(seed);
        const Outcome o = compare(calls, work);
        const std::string dir = g_out + (g_errors ? "/errors-seed-" : "/seed-") + std::to_string(seed);
        if (!o.differs) {
            std::filesystem::remove_all(dir);  // a repro of an earlier run, which this one no longer has
            if (o.why.empty()) passed++;
            else {  // both sides failed alike: nothing was compared, and it is said
                not_run++;
                std::printf("seed %u: not compared: %s\n", seed, o.why.c_str());
            }
            continue;
        }
        failed++;
        mkdir(dir.c_str(), 0777);
        write_calls(calls, dir + "/original.txt");
        const std::vector<Call> small = shrink(calls, o.kind, dir);
        const Outcome s = compare(small, dir);  // leaves the shrunk program's images in dir
        write_repro(small, seed, s, dir + "/repro.c");
        std::printf("seed %u: %s; shrunk from %zu to %zu calls: %s/repro.c\n", seed,
                    o.why.empty() ? (std::to_string(o.pixels) + " pixels differ, up to " + std::to_string(o.max_lsb) +
                                     " LSB")
                                        .c_str()
                                  : o.why.c_str(),
                    calls.size(), small.size(), dir.c_str());
        std::fflush(stdout);
    }
    std::printf("lightlab-fuzz: seeds %u-%u%s%s, reference%s against %s (llvmpipe)\n%d passed, %d failed", first,
                last, g_errors ? " with invalid calls" : "", g_shading == "phong" ? " under --shading phong" : "",
                g_reference == "spec" ? " (--reference spec)" : "", g_backend.c_str(), passed, failed);
    if (not_run) std::printf(", %d not compared (both sides failed to run)", not_run);
    std::printf("\n");
    if (g_errors) {
        std::printf("glGetError answers compared (shrinking runs included):");
        for (const auto &[answer, count] : g_answers) std::printf(" %s x%ld", answer.c_str(), count);
        std::printf("\n");
    }
    return failed || not_run ? 1 : 0;
}
