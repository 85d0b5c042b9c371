// GLU's quadrics (GLU 1.3 §6): gluSphere, gluCylinder, gluDisk and
// gluPartialDisk with every draw style, normal mode, orientation and texture
// setting, sending GL the same calls, in the same order and with the same
// float values, as libGLU 9.0 (Mesa's SGI-derived GLU, Debian 12's libglu1).
// tests/glu/ records both call for call (glu-trace, lightlab-glu-trace) and
// the test compares them bit for bit, so a lit gluSphere gives libGLU's
// pixels.
//
// The facts this follows, read off libGLU's calls:
// - Angles are rounded to float before sin and cos (2 pi i / slices, in
//   double, stored in a float); sin and cos are taken in double and stored
//   in float tables; a radius times a sine is a double product stored as
//   float; what is then sent is float arithmetic on those tables.
// - Slices and stacks above 239 are taken as 239 (libGLU's table size).
// - The sphere's poles are exact: the ring radius there is 0.
// - libGLU reads the sphere's bottom-pole normal (GLU_SMOOTH, no texture) at
//   slice index `stacks` of its slice tables; where stacks > slices that is
//   past what it wrote, and lightlab takes 0 there (what libGLU's zeroed
//   stack gives in practice; the pole's normal is then (0, 0, -1) up to
//   1e-7 either way).
#include "dispatch/dispatch.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"

#include <lightlab/glut.h>

#include <cmath>
#include <vector>

struct GLUquadric {
    GLenum draw_style = GLU_FILL;
    GLenum normals = GLU_SMOOTH;
    GLenum orientation = GLU_OUTSIDE;
    GLboolean texture = GL_FALSE;
    void(APIENTRY *error)(GLenum) = nullptr;
};

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSubdivisions = 239;  // libGLU's CACHE_SIZE - 1

void quadric_error(GLUquadric *q, GLenum error) {
    if (q->error) q->error(error);
}

float f(double v) { return static_cast<float>(v); }

// scale times the sin and cos of an angle rounded to float: the products in
// double, stored as float (libGLU's tables; a scale of 1 or -1 is exact).
void polar(double scale, float angle, float *sin_out, float *cos_out) {
    *sin_out = f(scale * std::sin(static_cast<double>(angle)));
    *cos_out = f(scale * std::cos(static_cast<double>(angle)));
}

void begin(GLenum mode) { ll::gl.Begin(mode); }
void end() { ll::gl.End(); }
void vertex(float x, float y, float z) { ll::gl.Vertex3f(x, y, z); }
void normal(float x, float y, float z) { ll::gl.Normal3f(x, y, z); }
void texcoord(float s, float t) { ll::gl.TexCoord2f(s, t); }

// The texture coordinate of index i of n, going down from 1: 1 - i / n in float.
float down(int i, int n) { return 1.0f - static_cast<float>(i) / static_cast<float>(n); }

// A quadric's settings as one draw reads them.
struct Settings {
    bool outside;
    GLenum normals, style;
    bool tex;
};

Settings settings_of(const GLUquadric *q) {
    return {q->orientation == GLU_OUTSIDE, q->normals, q->draw_style, static_cast<bool>(q->texture)};
}

}  // namespace

extern "C" {

GLUquadric *gluNewQuadric(void) { return new GLUquadric; }
void gluDeleteQuadric(GLUquadric *q) { delete q; }

void gluQuadricCallback(GLUquadric *q, GLenum which, void(APIENTRY *fn)(void)) {
    if (!q) return;
    if (which != GLU_ERROR) return quadric_error(q, GLU_INVALID_ENUM);
    q->error = reinterpret_cast<void(APIENTRY *)(GLenum)>(fn);
}

void gluQuadricDrawStyle(GLUquadric *q, GLenum style) {
    if (!q) return;
    if (style != GLU_POINT && style != GLU_LINE && style != GLU_FILL && style != GLU_SILHOUETTE)
        return quadric_error(q, GLU_INVALID_ENUM);
    q->draw_style = style;
}

void gluQuadricNormals(GLUquadric *q, GLenum normals) {
    if (!q) return;
    if (normals != GLU_SMOOTH && normals != GLU_FLAT && normals != GLU_NONE)
        return quadric_error(q, GLU_INVALID_ENUM);
    q->normals = normals;
}

void gluQuadricOrientation(GLUquadric *q, GLenum orientation) {
    if (!q) return;
    if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return quadric_error(q, GLU_INVALID_ENUM);
    q->orientation = orientation;
}

void gluQuadricTexture(GLUquadric *q, GLboolean texture) {
    if (q) q->texture = texture;
}

}  // extern "C"

// ---------------------------------------------------------------- sphere
// Slices go round the z axis (angle 0 on +y, x = sin, y = cos), stacks from
// the +z pole (j = 0) to the -z pole (j = stacks).
namespace {

// libGLU's sphere: its sine and cosine tables, then one draw style's
// strips. Tables 1: positions; 2: vertex normals; 3: face normals (half a
// step on); a: round the slices, b: down the stacks.
struct Sphere {
    static constexpr int n = kMaxSubdivisions + 1;
    Settings s;
    double radius;
    int slices, stacks;
    std::vector<float> sin1a = std::vector<float>(n, 0), cos1a = std::vector<float>(n, 0);
    std::vector<float> sin2a = std::vector<float>(n, 0), cos2a = std::vector<float>(n, 0);
    std::vector<float> sin3a = std::vector<float>(n, 0), cos3a = std::vector<float>(n, 0);
    std::vector<float> sin1b = std::vector<float>(n, 0), cos1b = std::vector<float>(n, 0);
    std::vector<float> sin2b = std::vector<float>(n, 0), cos2b = std::vector<float>(n, 0);
    std::vector<float> sin3b = std::vector<float>(n, 0), cos3b = std::vector<float>(n, 0);

    Sphere(Settings settings, double r, int sl, int st) : s(settings), radius(r), slices(sl), stacks(st) {
        fill_tables();
    }

    void fill_tables() {
        // libGLU fills the vertex-normal tables for GLU_FLAT only under
        // GLU_LINE, yet reads them under GLU_SILHOUETTE and GLU_POINT too
        // (memory it never wrote: those flat normals are whatever was there);
        // lightlab fills them, so they are the GLU_LINE and GLU_SMOOTH ones.
        const bool need2 = s.normals == GLU_SMOOTH || (s.normals == GLU_FLAT && s.style != GLU_FILL);
        const bool need3 = s.normals == GLU_FLAT && s.style != GLU_POINT;
        const double sign = s.outside ? 1.0 : -1.0;
        for (int i = 0; i < slices; i++) {
            polar(1.0, f(2 * kPi * i / slices), &sin1a[i], &cos1a[i]);
            if (need2) {
                sin2a[i] = sin1a[i];
                cos2a[i] = cos1a[i];
            }
        }
        for (int j = 0; j <= stacks; j++) {
            const float angle = f(kPi * j / stacks);
            if (need2) polar(sign, angle, &sin2b[j], &cos2b[j]);
            polar(radius, angle, &sin1b[j], &cos1b[j]);
        }
        sin1b[0] = 0;  // the poles are points
        sin1b[stacks] = 0;
        if (need3) {
            for (int i = 0; i < slices; i++) polar(1.0, f(2 * kPi * (i - 0.5) / slices), &sin3a[i], &cos3a[i]);
            for (int j = 0; j <= stacks; j++) polar(sign, f(kPi * (j - 0.5) / stacks), &sin3b[j], &cos3b[j]);
        }
        sin1a[slices] = sin1a[0];
        cos1a[slices] = cos1a[0];
        if (need2) {
            sin2a[slices] = sin2a[0];
            cos2a[slices] = cos2a[0];
        }
        if (need3) {
            sin3a[slices] = sin3a[0];
            cos3a[slices] = cos3a[0];
        }
    }

    // GLU_FILL: without texture the poles are fans (with texture they are
    // strips too: the apex's texture coordinate differs per slice), then a
    // quad strip a stack.
    void fill() const {
        int start = 0, finish = stacks;
        if (!s.tex) {
            start = 1;
            finish = stacks - 1;
            // +z pole: from slice `slices` down (outside), or up (inside).
            pole_fan(0, 1, 1, s.outside);
            // -z pole: the other way round.
            pole_fan(stacks, stacks - 1, stacks, !s.outside);
        }
        for (int j = start; j < finish; j++) band(j);
    }

    // The fan round pole `pole` (0 or stacks) to ring `ring` next to it, its
    // flat normals those of stack `face`, going from slice `slices` down
    // when `descending`, else up.
    void pole_fan(int pole, int ring, int face, bool descending) const {
        const float sintemp2 = sin1b[ring], zhigh = cos1b[ring];
        float sintemp3 = 0, costemp3 = 0;
        if (s.normals == GLU_FLAT) {
            sintemp3 = sin3b[face];
            costemp3 = cos3b[face];
        } else if (s.normals == GLU_SMOOTH) {
            sintemp3 = sin2b[ring];
            costemp3 = cos2b[ring];
            // libGLU's index at the -z pole: `stacks`, into the slice tables
            // too (see the top of this file).
            normal(sin2a[pole] * sin2b[pole], cos2a[pole] * sin2b[pole], cos2b[pole]);
        }
        begin(GL_TRIANGLE_FAN);
        vertex(0.0f, 0.0f, pole == 0 ? f(radius) : f(-radius));
        for (int k = 0; k <= slices; k++) {
            const int i = descending ? slices - k : k;
            if (s.normals == GLU_SMOOTH) normal(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
            if (s.normals == GLU_FLAT) {
                if (descending && i != slices) normal(sin3a[i + 1] * sintemp3, cos3a[i + 1] * sintemp3, costemp3);
                if (!descending) normal(sin3a[i] * sintemp3, cos3a[i] * sintemp3, costemp3);
            }
            vertex(sintemp2 * sin1a[i], sintemp2 * cos1a[i], zhigh);
        }
        end();
    }

    // The quad strip between stacks j and j + 1.
    void band(int j) const {
        const bool outside = s.outside, tex = s.tex;
        const float zlow = cos1b[j], zhigh = cos1b[j + 1], sintemp1 = sin1b[j], sintemp2 = sin1b[j + 1];
        float sintemp3 = 0, costemp3 = 0, sintemp4 = 0, costemp4 = 0;
        if (s.normals == GLU_FLAT) {
            sintemp4 = sin3b[j + 1];
            costemp4 = cos3b[j + 1];
        } else if (s.normals == GLU_SMOOTH) {
            sintemp3 = outside ? sin2b[j + 1] : sin2b[j];
            costemp3 = outside ? cos2b[j + 1] : cos2b[j];
            sintemp4 = outside ? sin2b[j] : sin2b[j + 1];
            costemp4 = outside ? cos2b[j] : cos2b[j + 1];
        }
        begin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            if (s.normals == GLU_SMOOTH) normal(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
            if (outside) {
                if (tex) texcoord(down(i, slices), down(j + 1, stacks));
                vertex(sintemp2 * sin1a[i], sintemp2 * cos1a[i], zhigh);
            } else {
                if (tex) texcoord(down(i, slices), down(j, stacks));
                vertex(sintemp1 * sin1a[i], sintemp1 * cos1a[i], zlow);
            }
            if (s.normals == GLU_SMOOTH) normal(sin2a[i] * sintemp4, cos2a[i] * sintemp4, costemp4);
            if (s.normals == GLU_FLAT) normal(sin3a[i] * sintemp4, cos3a[i] * sintemp4, costemp4);
            if (outside) {
                if (tex) texcoord(down(i, slices), down(j, stacks));
                vertex(sintemp1 * sin1a[i], sintemp1 * cos1a[i], zlow);
            } else {
                if (tex) texcoord(down(i, slices), down(j + 1, stacks));
                vertex(sintemp2 * sin1a[i], sintemp2 * cos1a[i], zhigh);
            }
        }
        end();
    }

    // GLU_POINT: every slice of every stack, poles included.
    void points() const {
        begin(GL_POINTS);
        for (int j = 0; j <= stacks; j++) {
            for (int i = 0; i < slices; i++) {
                if (s.normals == GLU_SMOOTH || s.normals == GLU_FLAT)
                    normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                if (s.tex) texcoord(down(i, slices), down(j, stacks));
                vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
            }
        }
        end();
    }

    // GLU_LINE and GLU_SILHOUETTE: the rings between the poles, then the
    // meridians from pole to pole.
    void lines() const {
        for (int j = 1; j < stacks; j++) {
            begin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (s.normals == GLU_FLAT) normal(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]);
                if (s.normals == GLU_SMOOTH) normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                if (s.tex) texcoord(down(i, slices), down(j, stacks));
                vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
            }
            end();
        }
        for (int i = 0; i < slices; i++) {
            begin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                if (s.normals == GLU_FLAT) normal(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]);
                if (s.normals == GLU_SMOOTH) normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                if (s.tex) texcoord(down(i, slices), down(j, stacks));
                vertex(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]);
            }
            end();
        }
    }
};

}  // namespace

extern "C" void gluSphere(GLUquadric *q, GLdouble radius, GLint slices, GLint stacks) {
    ll::explain_draw("gluSphere",
                 {static_cast<double>(radius), static_cast<double>(slices), static_cast<double>(stacks)});
    if (!q) return;
    ll::ta_draw(q->normals != GLU_NONE);
    slices = std::min(slices, kMaxSubdivisions);
    stacks = std::min(stacks, kMaxSubdivisions);
    if (slices < 2 || stacks < 1 || radius < 0.0) return quadric_error(q, GLU_INVALID_VALUE);
    const Sphere sphere(settings_of(q), radius, slices, stacks);
    if (sphere.s.style == GLU_FILL) return sphere.fill();
    if (sphere.s.style == GLU_POINT) return sphere.points();
    sphere.lines();
}

// ---------------------------------------------------------------- cylinder
// Along +z from z = 0 (radius `base`) to z = height (radius `top`); slices
// as the sphere's. A cone is a cylinder with a zero radius.
namespace {

// libGLU's cylinder: the side's slope, its sine and cosine tables round the
// slices (1: positions; 2: vertex normals; 3: face normals, half a step
// on), then one draw style's strips.
struct Cylinder {
    static constexpr int n = kMaxSubdivisions + 1;
    Settings s;
    double base, height;
    int slices, stacks;
    float delta_radius, z_normal = 0;
    std::vector<float> sin1 = std::vector<float>(n, 0), cos1 = std::vector<float>(n, 0);
    std::vector<float> sin2 = std::vector<float>(n, 0), cos2 = std::vector<float>(n, 0);
    std::vector<float> sin3 = std::vector<float>(n, 0), cos3 = std::vector<float>(n, 0);

    Cylinder(Settings settings, double b, double t, double h, int sl, int st)
        : s(settings), base(b), height(h), slices(sl), stacks(st), delta_radius(f(b - t)) {}

    // The side's slope gives every normal the same z and xy length; false
    // where the side has no length (libGLU's GLU_INVALID_VALUE).
    bool fill_tables() {
        const float length = f(std::sqrt(delta_radius * delta_radius + height * height));
        if (length == 0.0f) return false;
        z_normal = delta_radius / length;
        const float xy_ratio = f(height / length);
        // As the sphere's (see fill_tables there): libGLU leaves the vertex
        // normals unwritten for GLU_FLAT under GLU_SILHOUETTE and GLU_POINT.
        const bool need2 = s.normals == GLU_SMOOTH || (s.normals == GLU_FLAT && s.style != GLU_FILL);
        const bool need3 = s.normals == GLU_FLAT && s.style != GLU_POINT;
        const double normal_scale = (s.outside ? 1.0 : -1.0) * xy_ratio;
        for (int i = 0; i < slices; i++) {
            const float angle = f(2 * kPi * i / slices);
            if (need2) polar(normal_scale, angle, &sin2[i], &cos2[i]);
            polar(1.0, angle, &sin1[i], &cos1[i]);
        }
        if (need3)
            for (int i = 0; i < slices; i++) polar(normal_scale, f(2 * kPi * (i - 0.5) / slices), &sin3[i], &cos3[i]);
        sin1[slices] = sin1[0];
        cos1[slices] = cos1[0];
        sin2[slices] = sin2[0];
        cos2[slices] = cos2[0];
        sin3[slices] = sin3[0];
        cos3[slices] = cos3[0];
        return true;
    }

    // Stack j: its height and radius, in libGLU's float steps.
    float z_at(int j) const { return f(j * height / stacks); }
    float radius_at(int j) const { return f(base - delta_radius * (static_cast<float>(j) / stacks)); }
    void side_normal(int i) const {
        if (s.normals == GLU_FLAT) normal(sin3[i], cos3[i], z_normal);
        if (s.normals == GLU_SMOOTH) normal(sin2[i], cos2[i], z_normal);
    }
    void point(int i, int j, float radius, float z) const {
        if (s.tex) texcoord(down(i, slices), static_cast<float>(j) / stacks);
        vertex(radius * sin1[i], radius * cos1[i], z);
    }
    // The line strip round stack j, with the side's normals.
    void ring(int j) const {
        const float z = z_at(j), r = radius_at(j);
        begin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; i++) {
            side_normal(i);
            point(i, j, r, z);
        }
        end();
    }

    // GLU_FILL: a quad strip a stack.
    void fill() const {
        for (int j = 0; j < stacks; j++) {
            const float zlow = z_at(j), zhigh = z_at(j + 1), rlow = radius_at(j), rhigh = radius_at(j + 1);
            begin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                side_normal(i);
                if (s.outside) {
                    point(i, j, rlow, zlow);
                    point(i, j + 1, rhigh, zhigh);
                } else {
                    point(i, j + 1, rhigh, zhigh);
                    point(i, j, rlow, zlow);
                }
            }
            end();
        }
    }

    // GLU_POINT: every stack of every slice, one normal a slice.
    void points() const {
        begin(GL_POINTS);
        for (int i = 0; i < slices; i++) {
            if (s.normals != GLU_NONE) normal(sin2[i], cos2[i], z_normal);
            for (int j = 0; j <= stacks; j++) point(i, j, radius_at(j), z_at(j));
        }
        end();
    }

    // GLU_LINE: the rings between the ends; then, as GLU_SILHOUETTE, the
    // two end rings and the lines along the side.
    void lines() const {
        if (s.style == GLU_LINE)
            for (int j = 1; j < stacks; j++) ring(j);
        for (int j = 0; j <= stacks; j += stacks) ring(j);
        for (int i = 0; i < slices; i++) {
            if (s.normals != GLU_NONE) normal(sin2[i], cos2[i], 0.0f);
            begin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) point(i, j, radius_at(j), z_at(j));
            end();
        }
    }
};

}  // namespace

extern "C" void gluCylinder(GLUquadric *q, GLdouble base, GLdouble top, GLdouble height, GLint slices,
                            GLint stacks) {
    ll::explain_draw("gluCylinder",
                 {static_cast<double>(base), static_cast<double>(top), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    if (!q) return;
    ll::ta_draw(q->normals != GLU_NONE);
    slices = std::min(slices, kMaxSubdivisions);
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0)
        return quadric_error(q, GLU_INVALID_VALUE);
    Cylinder cylinder(settings_of(q), base, top, height, slices, stacks);
    if (!cylinder.fill_tables()) return quadric_error(q, GLU_INVALID_VALUE);
    if (cylinder.s.style == GLU_FILL) return cylinder.fill();
    if (cylinder.s.style == GLU_POINT) return cylinder.points();
    cylinder.lines();
}

// ---------------------------------------------------------------- disks
// In the z = 0 plane, facing +z (GLU_OUTSIDE): rings ("loops") from the
// outer radius in; slices from startAngle (degrees, clockwise from +y, as
// x = sin, y = cos) over sweepAngle. gluDisk is the whole 360 degrees.
namespace {

// libGLU's partial disk: its sine and cosine table over the sweep, then one
// draw style's strips.
struct Disk {
    Settings s;
    double inner, outer;
    int slices, loops;
    bool whole;
    int spokes;  // the radial lines, for points and lines
    float delta_radius;
    std::vector<float> sin1 = std::vector<float>(kMaxSubdivisions + 1, 0);
    std::vector<float> cos1 = std::vector<float>(kMaxSubdivisions + 1, 0);

    // start and sweep as libGLU leaves them: sweep in [0, 360].
    Disk(Settings settings, double in, double out, int sl, int lo, double start, double sweep)
        : s(settings), inner(in), outer(out), slices(sl), loops(lo), whole(sweep == 360.0),
          spokes(whole ? slices : slices + 1), delta_radius(f(outer - inner)) {
        const float offset = f(start / 180.0 * kPi);
        for (int i = 0; i <= slices; i++) {
            polar(1.0, f(offset + ((kPi * sweep) / 180.0) * i / slices), &sin1[i], &cos1[i]);
        }
        if (whole) {
            sin1[slices] = sin1[0];
            cos1[slices] = cos1[0];
        }
    }

    float radius_at(int j) const { return f(outer - delta_radius * (static_cast<float>(j) / loops)); }
    // Texture coordinates map the outer circle onto [0, 1]^2.
    float tex_scale(float radius) const { return f(radius / outer / 2); }
    void point(int i, float radius, float scale) const {
        if (s.tex) texcoord(f(scale * sin1[i] + 0.5), f(scale * cos1[i] + 0.5));
        vertex(radius * sin1[i], radius * cos1[i], 0.0f);
    }
    // The line strip round ring j, slice by slice.
    void ring(int j) const {
        const float r = radius_at(j), scale = s.tex ? tex_scale(r) : 0.0f;
        begin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; i++) point(i, r, scale);
        end();
    }
    // The line strip along spoke i, ring by ring.
    void spoke(int i) const {
        begin(GL_LINE_STRIP);
        for (int j = 0; j <= loops; j++) {
            const float r = radius_at(j);
            point(i, r, s.tex ? tex_scale(r) : 0.0f);
        }
        end();
    }

    // GLU_FILL: with no hole the innermost ring is a fan round the centre;
    // the other rings are quad strips, from the outside in.
    void fill() const {
        int finish = loops;
        if (inner == 0.0) {
            finish = loops - 1;
            begin(GL_TRIANGLE_FAN);
            if (s.tex) texcoord(0.5f, 0.5f);
            vertex(0.0f, 0.0f, 0.0f);
            const float r = radius_at(loops - 1), scale = s.tex ? tex_scale(r) : 0.0f;
            for (int k = 0; k <= slices; k++) point(s.outside ? slices - k : k, r, scale);
            end();
        }
        for (int j = 0; j < finish; j++) {
            const float rlow = radius_at(j), rhigh = radius_at(j + 1);
            const float slow = s.tex ? tex_scale(rlow) : 0.0f, shigh = s.tex ? tex_scale(rhigh) : 0.0f;
            begin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (s.outside) {
                    point(i, rlow, slow);
                    point(i, rhigh, shigh);
                } else {
                    point(i, rhigh, shigh);
                    point(i, rlow, slow);
                }
            }
            end();
        }
    }

    // GLU_POINT: every ring of every spoke.
    void points() const {
        begin(GL_POINTS);
        for (int i = 0; i < spokes; i++)
            for (int j = 0; j <= loops; j++) {
                const float r = radius_at(j);
                point(i, r, s.tex ? tex_scale(r) : 0.0f);
            }
        end();
    }

    // GLU_LINE: the rings, then the spokes; a disk with no width is one
    // circle, at the inner radius in double.
    void lines() const {
        if (inner == outer) {
            begin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (s.tex) texcoord(f(sin1[i] / 2 + 0.5), f(cos1[i] / 2 + 0.5));
                vertex(f(inner * sin1[i]), f(inner * cos1[i]), 0.0f);
            }
            end();
            return;
        }
        for (int j = 0; j <= loops; j++) ring(j);
        for (int i = 0; i < spokes; i++) spoke(i);
    }

    // GLU_SILHOUETTE: the two straight edges of a partial disk, then the
    // outer and inner circles (one, where they are the same).
    void silhouette() const {
        if (!whole)
            for (int i = 0; i <= slices; i += slices) spoke(i);
        for (int j = 0; j <= loops; j += loops) {
            ring(j);
            if (inner == outer) break;
        }
    }
};

}  // namespace

extern "C" {

void gluPartialDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start,
                    GLdouble sweep) {
    ll::explain_draw("gluPartialDisk",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(slices), static_cast<double>(loops), static_cast<double>(start), static_cast<double>(sweep)});
    if (!q) return;
    ll::ta_draw(q->normals != GLU_NONE);
    slices = std::min(slices, kMaxSubdivisions);
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer)
        return quadric_error(q, GLU_INVALID_VALUE);
    const Settings settings = settings_of(q);
    if (sweep < -360.0) sweep = 360.0;  // libGLU's: a sweep below -360 is a whole disk
    if (sweep > 360.0) sweep = 360.0;
    if (sweep < 0) {
        start += sweep;
        sweep = -sweep;
    }
    const Disk disk(settings, inner, outer, slices, loops, start, sweep);
    if (settings.normals != GLU_NONE) normal(0.0f, 0.0f, settings.outside ? 1.0f : -1.0f);
    if (settings.style == GLU_FILL) return disk.fill();
    if (settings.style == GLU_POINT) return disk.points();
    if (settings.style == GLU_LINE) return disk.lines();
    disk.silhouette();
}

void gluDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
    ll::explain_draw("gluDisk",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(slices), static_cast<double>(loops)});
    gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}

}  // extern "C"
