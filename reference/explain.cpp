// The records --explain keeps (explain.h says what and why).
#include "explain.h"

#include "pipeline.h"

#include <cmath>

namespace ll::ref {

namespace {
ExplainRecords &records() { return *current().explain; }
}  // namespace

ClearRecord &explain_clear() { return records().clear; }

void explain_new_frame() {
    ExplainRecords &e = records();
    e.clear = ClearRecord();
    e.vertices.clear();
    e.fragments.clear();
    e.pending = false;
}

std::vector<VertexRecord> &explain_vertices() { return records().vertices; }
std::vector<FragmentRecord> &explain_fragments() { return records().fragments; }

void explain_array_index(int index) { records().array_index = index; }

void explain_call(const std::string &call) {
    records().call = call;
    records().ordinal = 0;
}

int explain_new_vertex() {
    ExplainRecords &e = records();
    VertexRecord r;
    r.call = e.call;
    r.ordinal = e.ordinal++;
    r.array_index = e.array_index;
    e.vertices.push_back(r);
    return static_cast<int>(e.vertices.size()) - 1;
}

void explain_primitive(const Context &ctx, const char *primitive, const WindowVertex *const *v, int count, int face,
                       bool flat, int provoking, int px, int py) {
    FragmentRecord r;
    r.primitive = primitive;
    r.count = count;
    r.face = face;
    r.flat = flat;
    r.provoking = flat ? provoking : -1;
    for (int i = 0; i < count; i++) {
        r.vertices[i] = v[i]->record;
        r.window[i][0] = v[i]->x;
        r.window[i][1] = v[i]->y;
        r.window[i][2] = v[i]->z;
    }
    const int first = v[0]->record;
    ExplainRecords &e = *ctx.explain;
    r.call = first >= 0 ? e.vertices[first].call : e.call;
    // The weights of the pixel centre (px + ½, py + ½): barycentric in
    // window coordinates, then each times 1/w_c and normalised (§3.5.1's
    // perspective-correct interpolation), in double.
    const double cx = px + 0.5, cy = py + 0.5;
    double b[3] = {1, 0, 0};
    if (count == 3) {
        auto area = [](double ax, double ay, double bx, double by, double qx, double qy) {
            return (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
        };
        const double total = area(v[0]->x, v[0]->y, v[1]->x, v[1]->y, v[2]->x, v[2]->y);
        for (int i = 0; i < 3 && total != 0; i++) {
            const WindowVertex *p = v[(i + 1) % 3], *q = v[(i + 2) % 3];
            b[i] = area(p->x, p->y, q->x, q->y, cx, cy) / total;
        }
    } else if (count == 2) {
        const double dx = v[1]->x - v[0]->x, dy = v[1]->y - v[0]->y, len2 = dx * dx + dy * dy;
        double t = len2 > 0 ? ((cx - v[0]->x) * dx + (cy - v[0]->y) * dy) / len2 : 0;
        t = std::fmin(1.0, std::fmax(0.0, t));
        b[0] = 1 - t;
        b[1] = t;
    }
    double sum = 0;
    for (int i = 0; i < count; i++) sum += b[i] * v[i]->inv_w;
    for (int i = 0; i < count; i++) r.weights[i] = sum != 0 ? b[i] * v[i]->inv_w / sum : b[i];
    e.fragments.push_back(r);
    e.pending = true;
}

FragmentRecord &explain_fragment_record() {
    ExplainRecords &e = records();
    if (!e.pending) {
        FragmentRecord r;
        r.call = e.call;
        r.primitive = "pixel rectangle";  // glBitmap, glDrawPixels
        e.fragments.push_back(r);
    }
    e.pending = false;
    return e.fragments.back();
}

}  // namespace ll::ref
