// The schematic diagrams of refraction (Snell's law, with the slide's
// numbers) and of transparency (diagrams.h).
#include "diagrams_kinds.h"

#include <cairo.h>

#include <cmath>
#include <utility>

namespace ll {
namespace diagram {

namespace {

// Snell's law, with the slide's numbers: θ_i = 30°, η_i = 1.0, η_r = 1.61.
struct Snell {
    double eta_i = 1.0, eta_r = 1.61, theta_i = 30;
    double theta_r() const { return deg(std::asin(eta_i / eta_r * std::sin(rad(theta_i)))); }
};

}  // namespace

void refraction(cairo_t *cr) {
    const Snell s;
    const double tr = s.theta_r(), ratio = s.eta_i / s.eta_r;
    // The slide's T = (η_i/η_r cos θ_i − cos θ_r) N − (η_i/η_r) L, with L
    // toward the source, N up.
    const dvec2 N(0, 1), L = polar(90 + s.theta_i);
    const dvec2 T = (ratio * std::cos(rad(s.theta_i)) - std::cos(rad(tr))) * N - ratio * L;
    page(cr, "Refração da luz: a lei de Snell",
         {"sin θ_r = (η_i/η_r) sin θ_i = (" + fixed(s.eta_i, 1) + "/" + fixed(s.eta_r, 2) + ")·sin " +
              fixed(s.theta_i, 0) + "° = " + fixed(ratio * std::sin(rad(s.theta_i)), 3) + ": θ_r = " + fixed(tr, 1) +
              "° (o slide: 18°).",
          "T = (η_i/η_r cos θ_i − cos θ_r)N − (η_i/η_r)L = (" + fixed(T.x, 3) + ", " + fixed(T.y, 3) +
              "), |T| = " + fixed(glm::length(T), 3) + ": o raio refratado. Parte da luz é refletida (R)."});
    const Frame f{cr, 450, 290, 1};
    cairo_set_source_rgb(cr, kGlass.r, kGlass.g, kGlass.b);
    cairo_rectangle(cr, 80, 290, 740, 200);
    cairo_fill(cr);
    line(f, {-370, 0}, {370, 0}, kInk, 2);
    line(f, {0, -190}, {0, 220}, kGrey, 1.2, true);
    arrow(f, L * 230.0, {0, 0}, kToLight, "", 2.5);
    label(f, "L", L * 240.0, 18, 0.5, kToLight);
    arrow(f, {0, 0}, dvec2(-L.x, L.y) * 200.0, kGrey, "R", 1.8);
    arrow(f, {0, 0}, T * 165.0, kReflected, "T");
    arrow(f, {0, 0}, {0, 120}, kNormal, "N");
    angle(f, {0, 0}, {0, 1}, L, 80, kToLight, "θ_i");
    angle(f, {0, 0}, {0, -1}, T, 90, kReflected, "θ_r");
    label(f, "ar: η_i = " + fixed(s.eta_i, 1), {-340, 30}, 16, 0);
    label(f, "vidro: η_r = " + fixed(s.eta_r, 2), {-340, -40}, 16, 0);
}

void refraction_slab(cairo_t *cr) {
    const Snell s;
    const double tr = s.theta_r(), t = 1.0;  // the slab's thickness, in its own unit
    const double shift = t * std::sin(rad(s.theta_i - tr)) / std::cos(rad(tr));
    page(cr, "Refração da luz: o caminho sai paralelo ao original",
         {"Atravessando uma placa de faces paralelas (θ_i = " + fixed(s.theta_i, 0) + "°, η_r = " + fixed(s.eta_r, 2) +
              ", θ_r = " + fixed(tr, 1) + "°), o raio sai na direção em que entrou,",
          "deslocado de t·sin(θ_i − θ_r)/cos θ_r = " + fixed(shift, 3) +
              "·t (t: a espessura); o modelo básico de transparência ignora esse desvio."});
    const double u = 200;  // device units per slab thickness
    const Frame f{cr, 380, 200, u};
    cairo_set_source_rgb(cr, kGlass.r, kGlass.g, kGlass.b);
    const dvec2 top_left = f.at({-1.6, 0});
    cairo_rectangle(cr, top_left.x, top_left.y, 3.6 * u, t * u);
    cairo_fill(cr);
    line(f, {-1.6, 0}, {2.0, 0}, kInk, 2);
    line(f, {-1.6, -t}, {2.0, -t}, kInk, 2);
    const dvec2 in = polar(-90 + s.theta_i);  // the ray's direction, down and right
    const dvec2 inside = polar(-90 + tr);
    const dvec2 enter(0, 0), leave = enter + inside * (t / std::cos(rad(tr)));
    arrow(f, enter - in * 0.7, enter, kToLight, "", 2.5);
    arrow(f, enter, leave, kReflected, "", 2.5);
    arrow(f, leave, leave + in * 0.45, kToLight, "", 2.5);
    line(f, enter, enter + in * (t / std::cos(rad(s.theta_i)) + 0.3), kGrey, 1.5, true);
    line(f, {0, 0.4}, {0, -0.3}, kGrey, 1, true);
    angle(f, enter, {0, 1}, -in, 60, kToLight, "θ_i");
    angle(f, enter, {0, -1}, inside, 70, kReflected, "θ_r");
    label(f, "ar", {-1.4, 0.3}, 16, 0);
    label(f, "vidro", {-1.4, -0.55}, 16, 0);
    label(f, "ar", {-1.4, -1.3}, 16, 0);
}

void transparency_blend(cairo_t *cr) {
    const double kt = 0.6;
    const dvec3 refl(0.9, 0.3, 0.2), trans(0.2, 0.4, 0.9), mix = (1 - kt) * refl + kt * trans;
    page(cr, "Modelo básico de transparência: I = (1 − k_t)·I_refl + k_t·I_trans",
         {"A superfície transparente reflete I_refl e deixa passar, sem desvio, I_trans do objeto de trás; com k_t = " +
              fixed(kt, 1) + ":",
          "I = " + fixed(1 - kt, 1) + "·(" + fixed(refl.x, 1) + ", " + fixed(refl.y, 1) + ", " + fixed(refl.z, 1) +
              ") + " + fixed(kt, 1) + "·(" + fixed(trans.x, 1) + ", " + fixed(trans.y, 1) + ", " + fixed(trans.z, 1) +
              ") = (" + fixed(mix.x) + ", " + fixed(mix.y) + ", " + fixed(mix.z) + ").",
          "Em GL: o objeto de trás primeiro, depois a superfície, com blending (transparency)."});
    const Frame f{cr, 0, 0, 1};
    // The eye, the transparent surface, the object behind it.
    dot(f, {110, -280}, 10, kInk);
    text(cr, "olho", 110, 320, 15, 0.5);
    cairo_set_source_rgba(cr, refl.x, refl.y, refl.z, 1 - kt);
    cairo_rectangle(cr, 400, 110, 30, 340);
    cairo_fill(cr);
    text(cr, "superfície transparente (k_t)", 415, 100, 15, 0.5);
    dot(f, {690, -280}, 90, {trans.x, trans.y, trans.z});
    text(cr, "objeto opaco de trás", 690, 400, 15, 0.5);
    arrow(f, {600, -280}, {430, -280}, kReflected, "", 2);
    label(f, "I_trans", {520, -268}, 17);
    arrow(f, {400, -300}, {125, -300}, kToLight, "", 2);
    label(f, "(1 − k_t)·I_refl", {262, -320}, 16, 0.5, kToLight);
    arrow(f, {400, -262}, {125, -262}, kReflected, "", 2);
    label(f, "k_t·I_trans", {262, -250}, 16, 0.5, kReflected);
    // The three colours, computed by the formula.
    const std::pair<const char *, dvec3> swatches[] = {{"I_refl", refl}, {"I_trans", trans}, {"I", mix}};
    for (int k = 0; k < 3; k++) {
        const double x = 520 + 110.0 * k;
        cairo_set_source_rgb(cr, swatches[k].second.x, swatches[k].second.y, swatches[k].second.z);
        cairo_rectangle(cr, x, 440, 80, 40);
        cairo_fill(cr);
        text(cr, swatches[k].first, x + 40, 435, 15, 0.5);
    }
}

// Transparent and translucent: the same slab, light through it unbent in
// one and scattered in all directions in the other (the lobe ∝ cos, as a
// Lambertian surface reflects).
void transparent_translucent(cairo_t *cr) {
    page(cr, "Superfícies transparentes e translúcidas",
         {"Transparentes (vidro): a luz atravessa sem se espalhar e os objetos de trás são vistos nítidos. "
          "Translúcidos (plástico): a luz é transmitida e difundida em todas as direções, e o que está atrás "
          "só se vê borrado.",
          "GL faz o primeiro com blending (I = (1 − k_t)·I_refl + k_t·I_trans); o segundo, fixed-function GL não faz."});
    for (int panel = 0; panel < 2; panel++) {
        const Frame f{cr, 240 + 430.0 * panel, 300, 1};
        cairo_set_source_rgba(cr, panel == 0 ? 0.75 : 0.92, panel == 0 ? 0.88 : 0.9, panel == 0 ? 0.98 : 0.85,
                              panel == 0 ? 0.8 : 1.0);
        const dvec2 corner = f.at({-160, 30});
        cairo_rectangle(cr, corner.x, corner.y, 320, 60);
        cairo_fill(cr);
        line(f, {-160, 30}, {160, 30}, kInk, 2);
        line(f, {-160, -30}, {160, -30}, kInk, 2);
        label(f, panel == 0 ? "(a) transparente" : "(b) translúcido", {0, 220}, 17);
        for (int k = -2; k <= 2; k++) {
            const double x = 50.0 * k;
            arrow(f, {x, 190}, {x, 32}, kToLight, "", 1.8);
            if (panel == 0) {
                arrow(f, {x, -32}, {x, -150}, kToLight, "", 1.8);
            } else {
                // Out of each point, rays in every direction, ∝ cos from the normal.
                for (int j = -3; j <= 3; j++) {
                    const double a = 22.5 * j, len = 70 * std::cos(rad(a));
                    arrow(f, {x, -32}, dvec2(x, -32) + polar(-90 + a, len), {0.85, 0.6, 0.3}, "", 1.1);
                }
            }
        }
    }
}
}  // namespace diagram
}  // namespace ll
