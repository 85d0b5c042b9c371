// GLU's gluCylinder, as libGLU 9.0 draws it call for call (quadric.cpp says how
// lightlab follows libGLU's rounding).
#include "quadric.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"

#include <cmath>
#include <vector>

using namespace ll::glu;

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
