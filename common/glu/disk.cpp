// GLU's gluDisk and gluPartialDisk, as libGLU 9.0 draws it call for call (quadric.cpp says how
// lightlab follows libGLU's rounding).
#include "quadric.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"

#include <cmath>
#include <vector>

using namespace ll::glu;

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
