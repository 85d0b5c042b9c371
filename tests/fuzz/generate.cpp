// The fuzzer's programs (generate.h): the scene of each seed, and the same
// scene with invalid calls put in. Every value is drawn from a std::mt19937
// stream of the seed, so a seed is the same program on every machine.
#include "generate.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace fuzz {

namespace {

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

// The view: the clear colour, one of three projections, and now and then
// (always in perspective) an eye looking at the scene.
void view(Gen &g, std::vector<Call> &p) {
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
}

// The state of the whole scene: the depth test, flat shading, normalized
// normals, culling and blending, each now and then.
void global_state(Gen &g, std::vector<Call> &p) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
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
}

// GL_LIGHTl: on, its position (a direction now and then), its colours, and
// now and then a spotlight and attenuation.
void light(Gen &g, std::vector<Call> &p, unsigned l) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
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

// Lighting, most of the time: the light model and one to three lights.
// Returns whether lighting is on (the objects then have materials).
bool lighting_state(Gen &g, std::vector<Call> &p) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    const bool lighting = g.chance(85);
    if (lighting) {
        add("glEnable", {"GL_LIGHTING"});
        if (g.chance(50)) add("glLightModelfv", {"GL_LIGHT_MODEL_AMBIENT", g.num(0, 0.5), g.num(0, 0.5), g.num(0, 0.5), "1"});
        if (g.chance(30)) add("glLightModeli", {"GL_LIGHT_MODEL_LOCAL_VIEWER", "1"});
        if (g.chance(20)) add("glLightModeli", {"GL_LIGHT_MODEL_TWO_SIDE", "1"});
        const unsigned lights = 1 + g.pick(3);
        for (unsigned l = 0; l < lights; l++) light(g, p, l);
    }
    return lighting;
}

// An object's transformation: a translation, now and then a rotation and a
// scaling.
void transform(Gen &g, std::vector<Call> &p) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    add("glTranslatef", {g.num(-1.5, 1.5), g.num(-1.5, 1.5), g.num(-1, 1)});
    if (g.chance(60)) add("glRotatef", {g.num(-180, 180), g.num(-1, 1), g.num(-1, 1), g.num(0.25, 1)});
    if (g.chance(30)) add("glScalef", {g.num(0.5, 1.5), g.num(0.5, 1.5), g.num(0.5, 1.5)});
}

// An object's material under lighting (its terms on one face or both, and
// now and then glColorMaterial), or its colour without.
void material(Gen &g, std::vector<Call> &p, bool lighting) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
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
}

// An object's shape: a GLUT solid, or a glBegin/glEnd primitive of 3 to 12
// vertices with normals and colours now and then.
void shape(Gen &g, std::vector<Call> &p) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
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
}

// One object: the per-fragment state around it (its own stream), its
// transformation, material and shape, between glPushMatrix and
// glPopMatrix; then now and then a quadric or rectangle (a stream of its own).
void object(Gen &g, Gen &extra, Gen &fragment, std::vector<Call> &p, bool lighting) {
    auto add = [&](const std::string &name, std::vector<std::string> args = {}) { p.push_back({name, std::move(args)}); };
    const bool pushed = fragment_state(fragment, p);
    add("glPushMatrix");
    transform(g, p);
    material(g, p, lighting);
    shape(g, p);
    add("glPopMatrix");
    if (pushed) add("glPopAttrib");
    if (lighting && g.chance(30)) add("glDisable", {"GL_COLOR_MATERIAL"});
    extra_object(extra, p);
}

}  // namespace

// The steps draw from g in this order, and the fog, the per-fragment state
// and the extra objects from streams of their own: moving a step (or a
// draw within one) would change every seed's program.
std::vector<Call> generate(unsigned seed) {
    Gen g(seed), extra(seed * 2654435761u + 12345u), fragment(seed * 40503u + 977u), fog(seed * 69069u + 1u);
    std::vector<Call> p;
    view(g, p);
    global_state(g, p);
    const bool lighting = lighting_state(g, p);
    fog_state(fog, p);
    const unsigned objects = 1 + g.pick(4);
    for (unsigned o = 0; o < objects; o++) object(g, extra, fragment, p, lighting);
    return p;
}

namespace {

// ---- invalid calls -------------------------------------------------------------
// An enum a command does not take: a capability, a mode, a light, a
// parameter, a face, a blend factor (kind 21: the per-fragment commands',
// with a scissor box out of range and glPolygonOffset, wrong only inside
// glBegin/glEnd, beside them).
std::vector<Call> wrong_enum(Gen &g, unsigned kind, const std::string &L, const std::string &face,
                             const std::string (&four)[4]) {
    switch (kind) {
    case 0: return {{g.one_of<std::string>({"glEnable", "glDisable"}), {g.one_of<std::string>({"0x4008", "GL_FLAT", "0x7FFF", "GL_AMBIENT"})}}};
    case 1: return {{"glShadeModel", {g.one_of<std::string>({"GL_LIGHTING", "0x1B01", "GL_FRONT"})}}};
    case 2: return {{"glMatrixMode", {g.one_of<std::string>({"GL_LIGHTING", "GL_FLAT", "0x7FFF"})}}};
    case 6: return {{"glLightf", {g.one_of<std::string>({"0x4008", "0x3FFF", "GL_LIGHTING"}), "GL_SPOT_CUTOFF", "10"}}};
    case 7: return {{"glLightfv", {L, g.one_of<std::string>({"GL_SHININESS", "GL_EMISSION", "0x7FFF"}), four[0], four[1], four[2], four[3]}}};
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
    case 16:
        if (g.chance(50)) return {{"glLightModeli", {g.one_of<std::string>({"0x7FFF", "GL_AMBIENT"}), "1"}}};
        return {{"glLightModelfv", {g.one_of<std::string>({"GL_AMBIENT", "GL_LIGHT0"}), four[0], four[1], four[2], four[3]}}};
    default: {  // 21: the per-fragment state and the attribute stack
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
    }
}

// A value out of its range: a spotlight's cutoff and exponent, attenuation,
// a vector parameter through a scalar call, shininess, a projection's
// planes, the viewport's size, a line's width or a point's size.
std::vector<Call> out_of_range(Gen &g, unsigned kind, const std::string &L, const std::string &face) {
    switch (kind) {
    case 3: return {{"glLightf", {L, "GL_SPOT_CUTOFF", g.one_of<std::string>({"95", "-1", "90.015625", "180.5", "-180"})}}};
    case 4: return {{"glLightf", {L, "GL_SPOT_EXPONENT", g.one_of<std::string>({"129", "-0.5", "128.015625"})}}};
    case 5: return {{"glLightf", {L, g.one_of<std::string>({"GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"}), "-0.25"}}};
    case 8: return {{"glLightfv", {L, g.one_of<std::string>({"GL_SPOT_CUTOFF", "GL_SPOT_EXPONENT", "GL_LINEAR_ATTENUATION"}), "-2", "0", "0", "0"}}};
    case 9:
        // A vector parameter through glLightf: quirk scalar-call-vector-pname.
        // Not through glMaterialf: Mesa 22.3 then reads three floats past
        // its one argument (found here: stack garbage in the state dump), so
        // no implementation can agree with it.
        if (g.chance(30))
            return {{"glLightf", {L, g.one_of<std::string>({"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION"}), g.num(0, 1)}}};
        return {{"glMaterialf", {face, "GL_SHININESS", g.one_of<std::string>({"200", "-1", "128.015625"})}}};
    case 17: {
        const unsigned which = g.pick(4);
        if (which == 0) return {{"glOrtho", {"1", "1", "-1", "1", "-1", "1"}}};
        if (which == 1) return {{"glOrtho", {"-1", "1", "-1", "1", "2", "2"}}};
        if (which == 2) return {{"glFrustum", {"-1", "1", "-1", "1", g.one_of<std::string>({"0", "-1"}), "10"}}};
        return {{"glFrustum", {"-1", "1", "-1", "1", "5", "5"}}};
    }
    case 18: return {{"glViewport", {"0", "0", g.one_of<std::string>({"-1", "128"}), g.one_of<std::string>({"-1", "128"})}}};
    default:  // 19
        return {{g.one_of<std::string>({"glLineWidth", "glPointSize"}), {g.one_of<std::string>({"0", "-1"})}}};
    }
}

// A call out of order: glBegin/glEnd unpaired or with a mode that is not
// one, a stack pushed past its depth or popped empty, and calls valid
// here but not inside glBegin/glEnd.
std::vector<Call> out_of_order(Gen &g, unsigned kind) {
    switch (kind) {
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
    case 20: {  // valid here, an error inside glBegin/glEnd
        const unsigned which = g.pick(4);
        if (which == 0) return {{"glEnable", {"GL_LIGHTING"}}};
        if (which == 1) return {{"glShadeModel", {"GL_SMOOTH"}}};
        if (which == 2) return {{"glLightModeli", {"GL_LIGHT_MODEL_TWO_SIDE", "1"}}};
        return {{"glPushMatrix", {}}};
    }
    default: return {{"glGetError", {}}};  // inside glBegin/glEnd, an error itself
    }
}

// One erroneous call (a few lines for a stack overflow) of the kinds GL 2.1
// §2.5 and the command descriptions name: an enum a command does not take, a
// value out of its range, a stack pushed past its depth or popped empty,
// glBegin/glEnd out of order. Some are valid calls: put inside glBegin/glEnd
// by the caller, they are INVALID_OPERATION there (§2.6.3).
std::vector<Call> invalid_calls(Gen &g) {
    const std::string L = "GL_LIGHT" + g.integer(0, 2);
    const std::string face = g.one_of<std::string>({"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"});
    const std::string four[] = {g.num(0, 1), g.num(0, 1), g.num(0, 1), "1"};
    // One of 23 kinds, numbered as the seeds' programs have them: renumbering
    // one would change them.
    const unsigned kind = g.pick(23);
    switch (kind) {
    case 3: case 4: case 5: case 8: case 9: case 17: case 18: case 19: return out_of_range(g, kind, L, face);
    case 14: case 15: case 20: case 22: return out_of_order(g, kind);
    default: return wrong_enum(g, kind, L, face, four);
    }
}

}  // namespace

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

}  // namespace fuzz
