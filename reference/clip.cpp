// Clipping (GL 2.1 §2.12): against the view volume
//   −w_c ≤ x_c ≤ w_c,  −w_c ≤ y_c ≤ w_c,  −w_c ≤ z_c ≤ w_c.
// A new vertex on a plane gets P = t·P1 + (1−t)·P2 for every attribute
// (position, colours), t from the plane distances.
#include "pipeline.h"

#include <cstddef>

namespace ll::ref {

namespace {

// Signed distance to plane k (inside ≥ 0): w ± coordinate.
float distance(const ProcessedVertex &v, int k) {
    const int axis = k / 2;
    return (k % 2 == 0) ? v.clip[3] + v.clip[axis] : v.clip[3] - v.clip[axis];
}

Vec4 lerp(const Vec4 &in, const Vec4 &out, float t) {
    Vec4 r;
    for (int i = 0; i < 4; i++) r[i] = in[i] + t * (out[i] - in[i]);
    return r;
}

ProcessedVertex intersect(const ProcessedVertex &in, const ProcessedVertex &out, float d_in, float d_out) {
    const float t = d_in / (d_in - d_out);
    ProcessedVertex r = in;
    r.from_clipping = true;
    r.clip = lerp(in.clip, out.clip, t);
    r.eye = lerp(in.eye, out.eye, t);
    r.front = lerp(in.front, out.front, t);
    r.back = lerp(in.back, out.back, t);
    r.front_secondary = lerp(in.front_secondary, out.front_secondary, t);
    r.back_secondary = lerp(in.back_secondary, out.back_secondary, t);
    return r;
}

}  // namespace

std::vector<ProcessedVertex> clip_polygon(const std::vector<ProcessedVertex> &poly) {
    bool all_inside = true;
    for (const auto &v : poly)
        for (int k = 0; k < 6; k++) all_inside &= distance(v, k) >= 0;
    if (all_inside) return poly;
    std::vector<ProcessedVertex> cur = poly;
    for (int k = 0; k < 6 && !cur.empty(); k++) {
        std::vector<ProcessedVertex> next;
        for (std::size_t i = 0; i < cur.size(); i++) {
            const ProcessedVertex &a = cur[i], &b = cur[(i + 1) % cur.size()];
            const float da = distance(a, k), db = distance(b, k);
            if (da >= 0) next.push_back(a);
            if ((da >= 0) != (db >= 0)) next.push_back(da >= 0 ? intersect(a, b, da, db) : intersect(b, a, db, da));
        }
        cur.swap(next);
    }
    return cur;
}

bool clip_line(ProcessedVertex &a, ProcessedVertex &b) {
    for (int k = 0; k < 6; k++) {
        const float da = distance(a, k), db = distance(b, k);
        if (da < 0 && db < 0) return false;
        if (da < 0) a = intersect(b, a, db, da);
        else if (db < 0) b = intersect(a, b, da, db);
    }
    return true;
}

bool point_inside(const ProcessedVertex &v) {
    for (int k = 0; k < 6; k++)
        if (distance(v, k) < 0) return false;
    return true;
}

}  // namespace ll::ref
