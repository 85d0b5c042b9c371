// The schematic diagrams of Gouraud's and Phong's shading (diagrams.h):
// the averaged and the interpolated normals, and Gouraud's scan line,
// each number computed by the slide's formula.
#include "diagrams_kinds.h"

#include <cairo.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace ll {
namespace diagram {

// A profile of a curved surface (an arc) approximated by segments: the
// polygons' normals N_k and the averaged vertex normals N_V.
void gouraud_normals(cairo_t *cr) {
    const int segments = 6;
    std::vector<dvec2> p;
    for (int k = 0; k <= segments; k++) p.push_back(polar(150 - 120.0 * k / segments, 1.0));
    page(cr, "Gouraud: o vetor normal médio em cada vértice",
         {"N_V = Σ N_k / |Σ N_k|: a média das normais dos polígonos que compartilham o vértice (aqui, de perfil, dois",
          "por vértice); com N_V o modelo de iluminação é calculado em cada vértice e a intensidade é interpolada."});
    const Frame f{cr, 450, 640, 330};
    colour(cr, {0.8, 0.8, 0.8});
    cairo_set_line_width(cr, 1);
    cairo_new_path(cr);
    const dvec2 c = f.at({0, 0});
    cairo_arc(cr, c.x, c.y, 330, rad(-150), rad(-30));
    cairo_stroke(cr);
    for (int k = 0; k < segments; k++) {
        line(f, p[k], p[k + 1], kInk, 3);
        const dvec2 mid = (p[k] + p[k + 1]) * 0.5, n = glm::normalize(dvec2(p[k].y - p[k + 1].y, p[k + 1].x - p[k].x));
        arrow(f, mid, mid + n * 0.32, kGrey, k == 1 ? "N_k" : "", 1.8, 16);
    }
    for (int k = 1; k < segments; k++) {
        const dvec2 n1 = glm::normalize(dvec2(p[k - 1].y - p[k].y, p[k].x - p[k - 1].x));
        const dvec2 n2 = glm::normalize(dvec2(p[k].y - p[k + 1].y, p[k + 1].x - p[k].x));
        const dvec2 nv = glm::normalize(n1 + n2);
        dot(f, p[k], 4, kInk);
        arrow(f, p[k], p[k] + nv * 0.42, kNormal, k == 3 ? "N_V" : "", 2.6);
    }
}

// The slide's scan line: I_4 on edge 1–2, I_5 on edge 3–2, I_p between.
void gouraud_scanline(cairo_t *cr) {
    const dvec2 v1(330, 90), v2(150, 440), v3(700, 250);  // device, y down
    const double i1 = 0.95, i2 = 0.15, i3 = 0.6, ys = 330, xp = 380;
    auto edge = [](dvec2 a, dvec2 b, double ia, double ib, double y, double *x) {
        // I = (y − y_b)/(y_a − y_b)·I_a + (y_a − y)/(y_a − y_b)·I_b
        *x = b.x + (a.x - b.x) * (y - b.y) / (a.y - b.y);
        return (y - b.y) / (a.y - b.y) * ia + (a.y - y) / (a.y - b.y) * ib;
    };
    double x4 = 0, x5 = 0;
    const double i4 = edge(v1, v2, i1, i2, ys, &x4), i5 = edge(v3, v2, i3, i2, ys, &x5);
    const double ip = (x5 - xp) / (x5 - x4) * i4 + (xp - x4) / (x5 - x4) * i5;
    page(cr, "Gouraud: a intensidade ao longo de uma scan-line",
         {"I_4 = (y_4 − y_2)/(y_1 − y_2)·I_1 + (y_1 − y_4)/(y_1 − y_2)·I_2 = " + fixed(i4, 3) + ", I_5 (de I_3 e I_2) = " +
              fixed(i5, 3) + ";",
          "I_p = (x_5 − x_p)/(x_5 − x_4)·I_4 + (x_p − x_4)/(x_5 − x_4)·I_5 = " + fixed(ip, 3) + " (I_1 = " + fixed(i1) +
              ", I_2 = " + fixed(i2) + ", I_3 = " + fixed(i3) + ").",
          "O triângulo é pintado pelas mesmas fórmulas, scan-line a scan-line."});
    // The triangle, filled scan line by scan line with the slide's formulas.
    const int top = static_cast<int>(v1.y), bottom = static_cast<int>(v2.y);
    for (int y = top; y < bottom; y++) {
        const double yc = y + 0.5;
        double xa = 0, xb = 0;
        const double ia = edge(v1, v2, i1, i2, yc, &xa);
        const double ib = yc < v3.y ? edge(v1, v3, i1, i3, yc, &xb) : edge(v3, v2, i3, i2, yc, &xb);
        // Along the row I is linear in x: a linear gradient from I_4 to I_5 is exact.
        cairo_pattern_t *g = cairo_pattern_create_linear(xa, 0, xb, 0);
        cairo_pattern_add_color_stop_rgb(g, 0, ia, ia, ia);
        cairo_pattern_add_color_stop_rgb(g, 1, ib, ib, ib);
        cairo_set_source(cr, g);
        cairo_rectangle(cr, xa, y, xb - xa, 1.02);
        cairo_fill(cr);
        cairo_pattern_destroy(g);
    }
    const Frame f{cr, 0, 0, 1};
    auto P = [](dvec2 d) { return dvec2(d.x, -d.y); };
    line(f, P(v1), P(v2), kInk, 2);
    line(f, P(v2), P(v3), kInk, 2);
    line(f, P(v3), P(v1), kInk, 2);
    line(f, {60, -ys}, {820, -ys}, kReflected, 1.5, true);
    text(cr, "scan-line", 830, ys + 5, 15, 0, kReflected);
    const std::pair<std::string, dvec2> points[] = {{"1", v1}, {"2", v2}, {"3", v3},
                                                    {"4", {x4, ys}}, {"5", {x5, ys}}, {"p", {xp, ys}}};
    for (const auto &pt : points) {
        dot(f, P(pt.second), 5, pt.first == "p" ? kToLight : kInk);
        const double dx = pt.first == "3" ? 14 : pt.first == "2" ? -22 : 0;
        text(cr, pt.first, pt.second.x + dx, pt.second.y - 12, 18, 0.5, pt.first == "p" ? kToLight : kInk);
    }
}

// Phong: the normal interpolated along an edge, N = (y − y_2)/(y_1 − y_2)·N_1 + (y_1 − y)/(y_1 − y_2)·N_2.
void phong_normals(cairo_t *cr) {
    const dvec2 p1(-0.9, 0.55), p2(0.9, -0.35);
    const dvec2 n1 = glm::normalize(dvec2(-0.55, 1)), n2 = glm::normalize(dvec2(0.75, 1));
    page(cr, "Rendering de Phong: as normais interpoladas",
         {"Ao longo da aresta de 1 a 2, N = (y − y_2)/(y_1 − y_2)·N_1 + (y_1 − y)/(y_1 − y_2)·N_2, normalizado; o modelo de",
          "iluminação é calculado em cada pixel com a normal interpolada (lightlab: --shading phong)."});
    const Frame f{cr, 450, 330, 250};
    line(f, p1, p2, kInk, 3);
    arrow(f, p1, p1 + n1 * 0.5, kNormal, "N_1", 2.6);
    arrow(f, p2, p2 + n2 * 0.5, kNormal, "N_2", 2.6);
    for (int k = 1; k < 8; k++) {
        const double t = k / 8.0;
        const dvec2 p = p1 + (p2 - p1) * t;
        const double w1 = (p.y - p2.y) / (p1.y - p2.y), w2 = (p1.y - p.y) / (p1.y - p2.y);
        const dvec2 n = glm::normalize(w1 * n1 + w2 * n2);
        arrow(f, p, p + n * 0.4, kReflected, k == 4 ? "N" : "", 1.8, 17);
    }
    dot(f, p1, 5, kInk);
    dot(f, p2, 5, kInk);
    label(f, "1", p1 + dvec2(-0.08, -0.09), 18);
    label(f, "2", p2 + dvec2(0.06, -0.1), 18);
}
}  // namespace diagram
}  // namespace ll
