// The records --explain keeps (explain.h says what and why).
#include "explain.h"

#include "pipeline.h"

#include <cmath>

namespace ll::ref {

int g_explain_x = -1, g_explain_y = -1;

namespace {
std::vector<VertexRecord> g_vertices;
std::vector<FragmentRecord> g_fragments;
std::string g_call = "a GL call before the first frame";
int g_ordinal = 0;
int g_array_index = -1;
bool g_pending = false;  // explain_primitive's record waits for its fragment
}  // namespace

void set_explain_pixel(int x, int y) {
    g_explain_x = x;
    g_explain_y = y;
}

ClearRecord &explain_clear() {
    static ClearRecord c;
    return c;
}

void explain_new_frame() {
    explain_clear() = ClearRecord();
    g_vertices.clear();
    g_fragments.clear();
    g_pending = false;
}

std::vector<VertexRecord> &explain_vertices() { return g_vertices; }
std::vector<FragmentRecord> &explain_fragments() { return g_fragments; }

void explain_array_index(int index) { g_array_index = index; }

void explain_call(const std::string &call) {
    g_call = call;
    g_ordinal = 0;
}

int explain_new_vertex() {
    VertexRecord r;
    r.call = g_call;
    r.ordinal = g_ordinal++;
    r.array_index = g_array_index;
    g_vertices.push_back(r);
    return static_cast<int>(g_vertices.size()) - 1;
}

void explain_primitive(const Context &, const char *primitive, const WindowVertex *const *v, int count, int face,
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
    r.call = first >= 0 ? g_vertices[first].call : g_call;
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
    g_fragments.push_back(r);
    g_pending = true;
}

FragmentRecord &explain_fragment_record() {
    if (!g_pending) {
        FragmentRecord r;
        r.call = g_call;
        r.primitive = "pixel rectangle";  // glBitmap, glDrawPixels
        g_fragments.push_back(r);
    }
    g_pending = false;
    return g_fragments.back();
}

}  // namespace ll::ref
