// GLU's gluSphere, as libGLU 9.0 draws it call for call (quadric.cpp says how
// lightlab follows libGLU's rounding).
#include "quadric.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"

#include <cmath>
#include <vector>

using namespace ll::glu;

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
