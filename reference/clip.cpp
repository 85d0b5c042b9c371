// Clipping (GL 2.1 §2.12): against the view volume
//   −w_c ≤ x_c ≤ w_c,  −w_c ≤ y_c ≤ w_c,  −w_c ≤ z_c ≤ w_c,
// then against each enabled user clip plane, (p1 p2 p3 p4)·P⁻¹·(x_c y_c z_c w_c)ᵀ ≥ 0
// (Mesa keeps the planes in clip coordinates: Derived::user_planes).
// A new vertex on a plane gets P = t·P1 + (1−t)·P2 for every attribute
// (position, colours), t from the plane distances.
#include "explain.h"
#include "pipeline.h"

#include <cmath>

#include <cstddef>

namespace ll::ref {

namespace {

// The six planes in the order Mesa's draw module clips against them
// (draw_context.c): x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≥ −w, z ≤ w; a
// vertex's distance to plane k is dot4(clip, plane_k), summed left to right.
constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1}};

// The user clip planes of the draw in progress (UserClipPlanes), after the
// six (planes 6...); none outside a draw.
const std::vector<Vec4> &user_planes() {
    static const std::vector<Vec4> none;
    const Context *c = current_or_null();  // a stage may run with no context (the unit tests)
    const std::vector<Vec4> *planes = c ? c->drawing_user_planes : nullptr;
    return planes ? *planes : none;
}
int plane_count() { return 6 + static_cast<int>(user_planes().size()); }

float distance(const ProcessedVertex &v, int k) {
    const float *p = k < 6 ? kPlanes[k] : user_planes()[k - 6].data();
    return v.clip[0] * p[0] + v.clip[1] * p[1] + v.clip[2] * p[2] + v.clip[3] * p[3];
}

// Which planes a vertex is strictly outside of (bit k: plane k); a user
// plane's distance is negative there (draw_llvm's clip mask).
unsigned outside_mask(const ProcessedVertex &v) {
    const float x = v.clip[0], y = v.clip[1], z = v.clip[2], w = v.clip[3];
    unsigned mask = (x > w ? 1u : 0u) | (0 > x + w ? 2u : 0u) | (y > w ? 4u : 0u) | (0 > y + w ? 8u : 0u) |
                    (0 > z + w ? 16u : 0u) | (z > w ? 32u : 0u);
    const int n = plane_count();
    for (int k = 6; k < n; k++)
        if (distance(v, k) < 0.0f) mask |= 1u << k;
    return mask;
}

// out + t·(in − out), for every component.
Vec4 lerp(float t, const Vec4 &out, const Vec4 &in) {
    Vec4 r;
    for (int i = 0; i < 4; i++) r[i] = out[i] + t * (in[i] - out[i]);
    return r;
}

// The vertex on the plane between `out` and `in`, t measured from `out`.
ProcessedVertex interpolate(float t, const ProcessedVertex &out, const ProcessedVertex &in) {
    ProcessedVertex r = out;
    r.from_clipping = true;
    r.clip = lerp(t, out.clip, in.clip);
    r.eye = lerp(t, out.eye, in.eye);
    r.front = lerp(t, out.front, in.front);
    r.back = lerp(t, out.back, in.back);
    r.front_secondary = lerp(t, out.front_secondary, in.front_secondary);
    r.back_secondary = lerp(t, out.back_secondary, in.back_secondary);
    r.fog_coord = out.fog_coord + t * (in.fog_coord - out.fog_coord);
    for (int k = 0; k < 3; k++) {
        r.lit_position[k] = out.lit_position[k] + t * (in.lit_position[k] - out.lit_position[k]);
        r.lit_normal[k] = out.lit_normal[k] + t * (in.lit_normal[k] - out.lit_normal[k]);
    }
    r.lit_color = lerp(t, out.lit_color, in.lit_color);
    if (explaining()) {
        r.record = explain_new_vertex();
        VertexRecord &rec = explain_vertices()[r.record];
        rec.clipped = true;
        rec.from = out.record;
        rec.to = in.record;
        rec.t = t;
        rec.eye = r.eye;
        rec.face[0].colour = r.front;
        rec.face[1].colour = r.back;
    }
    return r;
}

// The crossing of the edge prev → vert (distances dp_prev, dp), computed
// from the end nearer the plane, as draw_pipe_clip.c does.
ProcessedVertex crossing(const ProcessedVertex &prev, float dp_prev, const ProcessedVertex &vert, float dp) {
    const float denom = dp - dp_prev;
    if (dp < 0.0f)  // leaving
        return -dp < dp_prev ? interpolate(dp / denom, vert, prev) : interpolate(-dp_prev / denom, prev, vert);
    return -dp_prev < dp ? interpolate(-dp_prev / denom, prev, vert) : interpolate(dp / denom, vert, prev);
}

}  // namespace

UserClipPlanes::UserClipPlanes(const std::vector<Vec4> &planes) : previous_(current().drawing_user_planes) {
    current().drawing_user_planes = &planes;
}
UserClipPlanes::~UserClipPlanes() { current().drawing_user_planes = previous_; }

std::vector<ProcessedVertex> clip_polygon(const std::vector<ProcessedVertex> &poly, std::vector<bool> *edge_flags) {
    unsigned mask = 0, all = ~0u;
    for (const auto &v : poly) {
        const unsigned m = outside_mask(v);
        mask |= m;
        all &= m;
    }
    if (mask == 0) return poly;
    if (all != 0) return {};  // every vertex outside one plane: gone, as draw_pipe_clip.c's clip_tri
    std::vector<ProcessedVertex> in = poly, out;
    std::vector<bool> flags_in = edge_flags ? *edge_flags : std::vector<bool>(poly.size(), true), flags_out;
    const int planes = plane_count();
    for (int k = 0; k < planes && in.size() >= 3; k++) {
        if (!(mask & (1u << k))) continue;
        out.clear();
        flags_out.clear();
        const size_t n = in.size();
        float dp_prev = distance(in[0], k);
        if (!std::isfinite(dp_prev)) return {};
        for (size_t i = 1; i <= n; i++) {
            const ProcessedVertex &prev = in[i - 1], &vert = in[i % n];
            const float dp = distance(vert, k);
            if (!std::isfinite(dp)) return {};
            bool crosses;
            if (dp_prev >= 0.0f) {
                out.push_back(prev);
                flags_out.push_back(flags_in[i - 1]);
                crosses = dp < 0.0f;
            } else {
                crosses = !(dp < 0.0f);
            }
            if (crosses) {
                out.push_back(crossing(prev, dp_prev, vert, dp));
                // Edge flags, as draw_pipe_clip.c sets them: the edge that
                // runs along the plane from where the polygon leaves it is
                // drawn for a user clip plane and not for the view volume;
                // the one from where it comes back in is part of the edge
                // it cut, and drawn if that edge was.
                flags_out.push_back(dp < 0.0f ? k >= 6 : flags_in[i - 1]);
            }
            dp_prev = dp;
        }
        in.swap(out);
        flags_in.swap(flags_out);
    }
    if (in.size() < 3) return {};
    if (edge_flags) *edge_flags = flags_in;
    return in;
}

bool clip_line(ProcessedVertex &a, ProcessedVertex &b) {
    // Mesa's line clipper (draw_pipe_clip.c do_clip_line), not the polygon
    // one: over the planes either end is outside of, t1 (from the far end)
    // and t0 (from the near end) are the largest crossings; the line is
    // gone when they meet (t0 + t1 >= 1) or a distance is not finite, and
    // only the ends that were outside move. With an end far away (1e30)
    // t rounds to 1 and Mesa drops the line, where crossing each plane in
    // turn would keep it.
    const unsigned ma = outside_mask(a), mb = outside_mask(b), mask = ma | mb;
    if (ma & mb) return false;  // both ends outside one plane: gone, as draw_pipe_clip.c's clip_line
    float t0 = 0, t1 = 0;
    const int planes = plane_count();
    for (int k = 0; k < planes; k++) {
        if (!(mask & (1u << k))) continue;
        const float dp0 = distance(a, k), dp1 = distance(b, k);
        if (!std::isfinite(dp0) || !std::isfinite(dp1)) return false;
        if (dp1 < 0.0f) { const float t = dp1 / (dp1 - dp0); t1 = t1 > t ? t1 : t; }
        if (dp0 < 0.0f) { const float t = dp0 / (dp0 - dp1); t0 = t0 > t ? t0 : t; }
        if (t0 + t1 >= 1.0f) return false;
    }
    const ProcessedVertex a0 = a, b0 = b;
    if (ma) a = interpolate(t0, a0, b0);
    if (mb) b = interpolate(t1, b0, a0);
    return true;
}

bool point_inside(const ProcessedVertex &v) {
    const int planes = plane_count();
    for (int k = 0; k < planes; k++)
        if (distance(v, k) < 0) return false;
    return true;
}

}  // namespace ll::ref
