// The reference's lighting commands (GL 2.1 §2.14): lights, the light model,
// materials, GL_COLOR_MATERIAL and the shade model.
// Each command has its entry's signature (commands.h); api.cpp puts them
// into the dispatch table.
#include "commands.h"
#include "ranges.h"

#include "display_list.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

namespace ll::ref {

// ---------------------------------------------------------------- lighting
void APIENTRY Lightfv(GLenum light, GLenum pname, const GLfloat *p) {
    Context &c = current();
    if (!outside_begin_end(c) || !p) return;
    Light *l = light_for(c, light);
    if (!l) return;
    const Mat4 &mv = c.modelview.stack.back();
    switch (pname) {
    case GL_AMBIENT: l->ambient = {p[0], p[1], p[2], p[3]}; break;
    case GL_DIFFUSE: l->diffuse = {p[0], p[1], p[2], p[3]}; break;
    case GL_SPECULAR: l->specular = {p[0], p[1], p[2], p[3]}; break;
    case GL_POSITION:
        // §2.14.1: the position is transformed by the modelview matrix now.
        l->position = transform(mv, Vec4{p[0], p[1], p[2], p[3]});
        break;
    case GL_SPOT_DIRECTION: {
        // The direction is transformed by the upper-left 3x3 of the modelview.
        const Vec4 d = transform(mv, Vec4{p[0], p[1], p[2], 0.0f});
        l->spot_direction = {d[0], d[1], d[2], 0.0f};
        break;
    }
    case GL_SPOT_EXPONENT:
        if (p[0] < 0 || p[0] > 128) return set_error(c, GL_INVALID_VALUE);
        l->spot_exponent = p[0];
        break;
    case GL_SPOT_CUTOFF:
        if (!spot_cutoff_valid(p[0])) return set_error(c, GL_INVALID_VALUE);
        l->spot_cutoff = p[0];
        break;
    case GL_CONSTANT_ATTENUATION:
        if (p[0] < 0) return set_error(c, GL_INVALID_VALUE);
        l->constant_attenuation = p[0];
        break;
    case GL_LINEAR_ATTENUATION:
        if (p[0] < 0) return set_error(c, GL_INVALID_VALUE);
        l->linear_attenuation = p[0];
        break;
    case GL_QUADRATIC_ATTENUATION:
        if (p[0] < 0) return set_error(c, GL_INVALID_VALUE);
        l->quadratic_attenuation = p[0];
        break;
    default: set_error(c, GL_INVALID_ENUM);
    }
}

namespace {

bool light_scalar(GLenum pname) {
    return pname == GL_SPOT_EXPONENT || pname == GL_SPOT_CUTOFF || pname == GL_CONSTANT_ATTENUATION ||
           pname == GL_LINEAR_ATTENUATION || pname == GL_QUADRATIC_ATTENUATION;
}

}  // namespace

// §2.14.1, §3.10 (commands.h): `vectors` are the vector parameters the v
// call takes, which Mesa accepts here.
bool scalar_pname_refused(GLenum pname, std::initializer_list<GLenum> scalars, std::initializer_list<GLenum> vectors) {
    for (GLenum s : scalars)
        if (pname == s) return false;
    if (quirk(QuirkId::ScalarCallVectorPname)) {
        for (GLenum v : vectors)
            if (pname == v && !current().in_begin_end) quirk_applied(QuirkId::ScalarCallVectorPname);
        return false;  // the v call then takes it, or refuses what it does not know
    }
    set_error(current(), GL_INVALID_ENUM);
    return true;
}

void APIENTRY Lightf(GLenum light, GLenum pname, GLfloat v) {
    if (scalar_pname_refused(pname,
                             {GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                              GL_QUADRATIC_ATTENUATION},
                             {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION}))
        return;
    const GLfloat p[4] = {v, 0, 0, 0};
    Lightfv(light, pname, p);
}

void APIENTRY Lightiv(GLenum light, GLenum pname, const GLint *v);

void APIENTRY LightModeliv(GLenum pname, const GLint *v);

// Quirk scalar-call-vector-pname through the integer calls: Mesa passes
// (v, 0, 0, 0) to the iv call, so a colour is converted as an integer
// colour (measured: glLighti(GL_LIGHT1, GL_POSITION, 2) gives (2, 0, 0, 0),
// glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1) gives (3, 1, 1, 1) / (2^32 - 1)).
void APIENTRY Lighti(GLenum light, GLenum pname, GLint v) {
    if (light_scalar(pname)) return Lightf(light, pname, static_cast<GLfloat>(v));
    if (scalar_pname_refused(pname, {}, {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION})) return;
    const GLint p[4] = {v, 0, 0, 0};
    Lightiv(light, pname, p);
}

void APIENTRY Lightiv(GLenum light, GLenum pname, const GLint *v) {
    if (!v) return;
    // §2.14.2: integer colours map [−2³¹, 2³¹−1] to [−1, 1]; other values convert directly.
    GLfloat p[4];
    const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
    const int n = (pname == GL_SPOT_DIRECTION) ? 3 : light_scalar(pname) ? 1 : 4;
    for (int i = 0; i < 4; i++)
        p[i] = i < n ? (color ? int_color(v[i]) : static_cast<GLfloat>(v[i])) : 0;
    Lightfv(light, pname, p);
}

void APIENTRY LightModelfv(GLenum pname, const GLfloat *p) {
    Context &c = current();
    if (!outside_begin_end(c) || !p) return;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: c.lighting.light_model_ambient = {p[0], p[1], p[2], p[3]}; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: c.lighting.light_model_local_viewer = p[0] != 0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: c.lighting.light_model_two_side = p[0] != 0; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
        const GLenum v = static_cast<GLenum>(p[0]);
        if (v != GL_SINGLE_COLOR && v != GL_SEPARATE_SPECULAR_COLOR) return set_error(c, GL_INVALID_ENUM);
        c.lighting.light_model_color_control = v;
        break;
    }
    default: set_error(c, GL_INVALID_ENUM);
    }
}

void APIENTRY LightModelf(GLenum pname, GLfloat v) {
    if (scalar_pname_refused(pname, {GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL},
                             {GL_LIGHT_MODEL_AMBIENT}))
        return;
    const GLfloat p[4] = {v, 0, 0, 0};
    LightModelfv(pname, p);
}

void APIENTRY LightModeli(GLenum pname, GLint v) {
    if (pname != GL_LIGHT_MODEL_AMBIENT) return LightModelf(pname, static_cast<GLfloat>(v));
    if (scalar_pname_refused(pname, {}, {GL_LIGHT_MODEL_AMBIENT})) return;
    const GLint p[4] = {v, 0, 0, 0};
    LightModeliv(pname, p);
}

void APIENTRY LightModeliv(GLenum pname, const GLint *v) {
    if (!v) return;
    // One value but for GL_LIGHT_MODEL_AMBIENT: read no further than the pname's.
    GLfloat p[4] = {0, 0, 0, 0};
    const int n = pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1;
    for (int i = 0; i < n; i++)
        p[i] = pname == GL_LIGHT_MODEL_AMBIENT ? int_color(v[i]) : static_cast<GLfloat>(v[i]);
    LightModelfv(pname, p);
}

namespace {

// Does GL_COLOR_MATERIAL make face f's property `prop` follow the current colour?
bool tracked(const Context &c, int f, GLenum prop) {
    if (!c.lighting.color_material) return false;
    const GLenum face = c.lighting.color_material_face, mode = c.lighting.color_material_mode;
    if (!(face == GL_FRONT_AND_BACK || (face == GL_FRONT && f == 0) || (face == GL_BACK && f == 1))) return false;
    return mode == prop || (mode == GL_AMBIENT_AND_DIFFUSE && (prop == GL_AMBIENT || prop == GL_DIFFUSE));
}

void set_material(Material &m, GLenum prop, const Vec4 &v) {
    switch (prop) {
    case GL_AMBIENT: m.ambient = v; break;
    case GL_DIFFUSE: m.diffuse = v; break;
    case GL_SPECULAR: m.specular = v; break;
    case GL_EMISSION: m.emission = v; break;
    default: m.shininess = v[0]; break;  // GL_SHININESS
    }
}

bool same_material(const Material &a, const Material &b) {
    return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular && a.emission == b.emission &&
           a.shininess == b.shininess;
}

// The material before the quirk's re-application is GL 2.1's (glMaterial,
// glEnable(GL_COLOR_MATERIAL) and glColor all took effect at once): where the
// re-application changes it, the quirk made a difference, and it is noted.
void note_if_changed(const Context &c, const Material (&before)[2]) {
    if (!same_material(c.lighting.material[0], before[0]) || !same_material(c.lighting.material[1], before[1]))
        quirk_applied(QuirkId::MaterialAtNextDraw);
}

// Applies what Mesa's vbo keeps pending: the glMaterial values made since the
// last draw, again, over a glEnable(GL_COLOR_MATERIAL) or glColorMaterial
// that came in between (tests/conformance/material-order.c), and a glColor
// made while GL_COLOR_MATERIAL was on; then nothing is pending. A draw (and
// glGetMaterialfv) applies the materials first and the colour over them.
// glGet of GL_CURRENT_COLOR or GL_CURRENT_NORMAL (flush_current) applies the
// colour first and the materials over it (measured on Mesa 22.3 with
// lightlab-fuzz --errors and tests/conformance/state-queries.c).
void apply_pending(Context &c, bool color_first) {
    if (c.pending_material.empty() && !c.color_since_draw) return;
    const Material before[2] = {c.lighting.material[0], c.lighting.material[1]};
    if (color_first && c.color_since_draw) track_color_material(c);
    for (const auto &p : c.pending_material) set_material(c.lighting.material[p.face], p.pname, p.value);
    if (!color_first && c.color_since_draw) track_color_material(c);
    c.pending_material.clear();
    c.color_since_draw = false;
    c.derived.valid = false;
    note_if_changed(c, before);
}

}  // namespace

// A draw: Mesa 22.3 applies what is pending (material-at-next-draw); a
// release without that quirk draws GL's material, and nothing stays pending.
void apply_pending_material(Context &c) {
    if (quirk(QuirkId::MaterialAtNextDraw)) return apply_pending(c, false);
    c.pending_material.clear();
    c.color_since_draw = false;
}
void flush_current(Context &c) {
    if (quirk(QuirkId::MaterialAtNextDraw)) apply_pending(c, true);
}

Material queried_material(Context &c, int face) {
    if (quirk(QuirkId::MaterialAtNextDraw)) {
        apply_pending(c, false);  // Mesa 22.3: the query applies it, as a draw does
        return c.lighting.material[face];
    }
    if (!quirk(QuirkId::MaterialQueryPending) || (c.pending_material.empty() && !c.color_since_draw))
        return c.lighting.material[face];
    // Quirk material-query-pending: the answer as if the pending glMaterial
    // were applied again (and a colour since the last draw over it), the
    // state itself left as GL made it.
    Material m[2] = {c.lighting.material[0], c.lighting.material[1]};
    for (const auto &p : c.pending_material) set_material(m[p.face], p.pname, p.value);
    if (c.color_since_draw) {
        const Material kept[2] = {c.lighting.material[0], c.lighting.material[1]};
        c.lighting.material[0] = m[0], c.lighting.material[1] = m[1];
        track_color_material(c);
        m[0] = c.lighting.material[0], m[1] = c.lighting.material[1];
        c.lighting.material[0] = kept[0], c.lighting.material[1] = kept[1];
    }
    if (!same_material(m[face], c.lighting.material[face])) quirk_applied(QuirkId::MaterialQueryPending);
    return m[face];
}

void APIENTRY Materialfv(GLenum face, GLenum pname, const GLfloat *p) {
    // Allowed between glBegin and glEnd (§2.6.3).
    Context &c = current();
    c.derived.valid = false;
    if (!p) return;
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return set_error(c, GL_INVALID_ENUM);
    if (pname == GL_SHININESS && (p[0] < 0 || p[0] > 128)) return set_error(c, GL_INVALID_VALUE);
    if (pname == GL_COLOR_INDEXES) unsupported("glMaterial(GL_COLOR_INDEXES)");
    if (pname != GL_AMBIENT && pname != GL_DIFFUSE && pname != GL_SPECULAR && pname != GL_EMISSION &&
        pname != GL_AMBIENT_AND_DIFFUSE && pname != GL_SHININESS)
        return set_error(c, GL_INVALID_ENUM);
    // GL_SHININESS takes one value: a program may pass the address of one float.
    const Vec4 v = pname == GL_SHININESS ? Vec4{p[0], 0, 0, 0} : Vec4{p[0], p[1], p[2], p[3]};
    if (!c.in_begin_end) flush_vertices(c);  // measured: it ends a GL_QUADS batch
    c.material_in_vertex_format = true;
    for (int f = 0; f < 2; f++) {
        if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
        for (GLenum prop : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
            if (!(prop == pname || (pname == GL_AMBIENT_AND_DIFFUSE && (prop == GL_AMBIENT || prop == GL_DIFFUSE))))
                continue;
            // §2.14.3: a property GL_COLOR_MATERIAL tracks is the current
            // colour; a glMaterial of it outside glBegin/glEnd changes
            // nothing (Mesa's material.c drops it the same way).
            if (!c.in_begin_end && tracked(c, f, prop)) continue;
            set_material(c.lighting.material[f], prop, v);
            // Quirk material-at-next-draw (§2.14.3 applies glMaterial at
            // once): Mesa 22.3's vbo keeps it as a current attribute and
            // applies it again at the next draw, so that it wins over a
            // glEnable(GL_COLOR_MATERIAL), glColorMaterial or glColor that
            // came in between (measured).
            if (!c.in_begin_end && (quirk(QuirkId::MaterialAtNextDraw) || quirk(QuirkId::MaterialQueryPending)))
                c.pending_material.push_back({f, prop, v});
        }
    }
}

void APIENTRY Materialf(GLenum face, GLenum pname, GLfloat v) {
    if (scalar_pname_refused(pname, {GL_SHININESS},
                             {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE}))
        return;
    const GLfloat p[4] = {v, 0, 0, 0};
    Materialfv(face, pname, p);
}

void APIENTRY Materiali(GLenum face, GLenum pname, GLint v) { Materialf(face, pname, static_cast<GLfloat>(v)); }

void APIENTRY Materialiv(GLenum face, GLenum pname, const GLint *v) {
    if (!v) return;
    GLfloat p[4] = {0, 0, 0, 0};
    const int n = pname == GL_SHININESS ? 1 : 4;  // GL_SHININESS: one value, as glMaterialfv's
    for (int i = 0; i < n; i++)
        p[i] = pname == GL_SHININESS ? static_cast<GLfloat>(v[i]) : int_color(v[i]);
    Materialfv(face, pname, p);
}

void APIENTRY ColorMaterial(GLenum face, GLenum mode) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return set_error(c, GL_INVALID_ENUM);
    if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
        mode != GL_AMBIENT_AND_DIFFUSE)
        return set_error(c, GL_INVALID_ENUM);
    c.lighting.color_material_face = face;
    c.lighting.color_material_mode = mode;
    track_color_material(c);
}

void APIENTRY ShadeModel(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (mode != GL_FLAT && mode != GL_SMOOTH) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.lighting.shade_model, mode);
}

}  // namespace ll::ref
