// The schematic diagrams of the sources of light and the kinds of
// reflection (diagrams.h). Where a diagram shows a curve the reference
// computes (the specular lobes), it uses the reference's own function
// (pow_llvmpipe).
#include "diagrams_kinds.h"

#include "reference/float_ops.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace ll {
namespace diagram {

void point_source(cairo_t *cr) {
    page(cr, "Fontes de luz puntuais: raios em direções radiais divergentes",
         {"Uma fonte puntual tem uma posição e emite igualmente em todas as direções;",
          "em GL: GL_POSITION = (x, y, z, 1), w = 1."});
    const Frame f{cr, 450, 285, 1};
    for (int k = 0; k < 16; k++) arrow(f, polar(22.5 * k, 30), polar(22.5 * k, 200), kToLight, "", 2);
    lamp(f, {0, 0}, 16);
}

void distant_source(cairo_t *cr) {
    page(cr, "Fontes de luz infinitamente distantes: uma única direção",
         {"Uma fonte muito distante (o sol) ilumina todos os pontos na mesma direção: os raios são paralelos;",
          "em GL: GL_POSITION = (x, y, z, 0), w = 0: só a direção, sem posição nem atenuação radial."});
    const Frame f{cr, 0, 0, 1};
    const dvec2 centre(560, -330), ray = glm::normalize(dvec2(1, -0.75));
    const double r = 110;
    dot(f, centre, r, {0.8, 0.8, 0.8});
    // Parallel rays, each stopped by the sphere or the floor.
    for (int k = -4; k <= 5; k++) {
        const dvec2 start = dvec2(230, -200) + dvec2(-ray.y, ray.x) * (34.0 * k);
        double t = (-470 - start.y) / ray.y;  // the floor, y = -470
        const dvec2 oc = start - centre;
        const double b = glm::dot(oc, ray), c = glm::dot(oc, oc) - r * r, disc = b * b - c;
        if (disc > 0 && -b - std::sqrt(disc) > 0) t = std::min(t, -b - std::sqrt(disc));
        arrow(f, start, start + ray * (t - 2), kToLight, "", 1.8);
    }
    surface(f, {60, -470}, {860, -470}, {0, -1});
    label(f, "direção da luz (paralela)", dvec2(110, -90), 15, 0, kToLight);
}

void warn_model(cairo_t *cr) {
    page(cr, "Fontes de luz estendidas e o modelo de Warn",
         {"Uma superfície emissora grande e próxima é aproximada por um grid de fontes direcionais (holofotes):",
          "cada uma com sua posição, V_light, θ_l e a_l (f_angatten = cos^a_l φ); a cena soma as contribuições."});
    const Frame f{cr, 0, 0, 1};
    cairo_set_source_rgb(cr, 0.98, 0.85, 0.35);
    cairo_rectangle(cr, 150, 90, 600, 26);
    cairo_fill(cr);
    text(cr, "superfície emissora", 450, 84, 15, 0.5);
    for (int k = 0; k < 6; k++) {
        const double x = 200 + 100.0 * k;
        cairo_move_to(cr, x, 116);
        cairo_line_to(cr, x - 70, 400);
        cairo_line_to(cr, x + 70, 400);
        cairo_close_path(cr);
        cairo_set_source_rgba(cr, 0.98, 0.8, 0.2, 0.16);
        cairo_fill(cr);
        arrow(f, {x, -116}, {x, -200}, kToLight, "", 2);
        dot(f, {x, -116}, 5, {0.7, 0.5, 0});
    }
    surface(f, {100, -400}, {800, -400}, {0, -1});
    text(cr, "V_light", 218, 190, 15, 0, kToLight);
    text(cr, "cena", 450, 440, 15, 0.5);
}

void reflection_kinds(cairo_t *cr) {
    page(cr, "Efeitos de luz: reflexão difusa, especular e luz de fundo (ambiente)",
         {"(a) difusa: uma superfície irregular espalha a luz em todas as direções; (b) especular: a luz se concentra",
          "em volta de R (o lóbulo é cos^n_s φ, n_s = 20, com o pow da referência); (c) ambiente: a luz refletida",
          "pelas outras superfícies chega de todos os lados, aproximada por k_a·I_a constante."});
    for (int panel = 0; panel < 3; panel++) {
        const Frame f{cr, 160 + 290.0 * panel, 380, 1};
        surface(f, {-120, 0}, {120, 0}, {0, -1});
        const char *names[] = {"(a) difusa", "(b) especular", "(c) ambiente"};
        label(f, names[panel], {0, -45}, 16);
        if (panel == 0) {
            arrow(f, polar(135, 170), {0, 0}, kToLight, "", 2.2);
            for (int k = 0; k < 9; k++) arrow(f, {0, 0}, polar(10 + 20.0 * k, 110), kReflected, "", 1.6);
        } else if (panel == 1) {
            arrow(f, polar(135, 170), {0, 0}, kToLight, "", 2.2);
            // The lobe r(φ) = cos^20 φ about R (45° above the surface).
            colour(cr, kReflected);
            cairo_set_line_width(cr, 2);
            cairo_new_path(cr);
            for (int i = 0; i <= 180; i++) {
                const double phi = -90 + i;
                const double r = 190 * ref::pow_llvmpipe(static_cast<float>(std::cos(rad(phi))), 20.0f);
                const dvec2 p = f.at(polar(45 + phi, r));
                if (i == 0) cairo_move_to(cr, p.x, p.y);
                else cairo_line_to(cr, p.x, p.y);
            }
            cairo_stroke(cr);
            arrow(f, {0, 0}, polar(45, 150), kReflected, "R", 2.2);
        } else {
            line(f, {100, 0}, {100, 230}, kInk, 3);
            const dvec2 path[] = {{-110, 200}, {-40, 0}, {100, 120}, {20, 0}, {100, 60}, {60, 0}, {0, 130}};
            for (int k = 0; k + 1 < 7; k++) arrow(f, path[k], path[k + 1], k == 0 ? kToLight : kGrey, "", 1.8);
        }
    }
}

void lambert_area(cairo_t *cr) {
    const double phi = 50;
    page(cr, "Lei do cosseno de Lambert: a área vista é dA·cos φ_N",
         {"Um elemento de área dA, visto (ou iluminado) numa direção a φ_N da normal N, ocupa só dA·cos φ_N",
          "da seção do feixe: a energia por unidade de área recebida é proporcional a cos φ_N (aqui φ_N = " +
              fixed(phi, 0) + "°, cos φ_N = " + fixed(std::cos(rad(phi)), 3) + ")."});
    const Frame f{cr, 450, 400, 1};
    const double half = 140;
    surface(f, {-260, 0}, {260, 0}, {0, -1});
    line(f, {-half, 0}, {half, 0}, kReflected, 6);
    label(f, "dA", {0, -30}, 18, 0.5, kReflected);
    arrow(f, {0, 0}, {0, 210}, kNormal, "N");
    const dvec2 dir = polar(90 + phi);  // toward the source
    for (double s : {-half, half}) line(f, {s, 0}, dvec2(s, 0) + dir * 340.0, kToLight, 1.8);
    for (int k = 1; k < 6; k++) {
        const double s = -half + 2 * half * k / 6;
        arrow(f, dvec2(s, 0) + dir * 340.0, {s, 0}, kToLight, "", 1.4);
    }
    // The beam's cross-section, across the rays, from 60 units up the
    // first ray to the last.
    const dvec2 a = dvec2(-half, 0) + dir * 60.0;
    const dvec2 foot = dvec2(half, 0) + dir * glm::dot(a - dvec2(half, 0), dir);
    line(f, a, foot, kInk, 2.5);
    label(f, "dA·cos φ_N", (a + foot) * 0.5 + dvec2(22, 10), 17, 0);
    angle(f, {0, 0}, {0, 1}, dir, 70, kToLight, "φ_N");
}

void diffuse_incidence(cairo_t *cr) {
    const double theta = 60;
    page(cr, "Reflexão difusa: o ângulo de incidência θ, cos θ = N·L",
         {"(a) o feixe de largura w incide perpendicularmente: ilumina uma área w; (b) a superfície inclinada de θ = " +
              fixed(theta, 0) + "°",
          "recebe o mesmo feixe numa área w/cos θ = " + fixed(1 / std::cos(rad(theta)), 1) +
              "w: a luz por unidade de área cai para cos θ = " + fixed(std::cos(rad(theta)), 2) + " = N·L."});
    for (int panel = 0; panel < 2; panel++) {
        const double tilt = panel == 0 ? 0 : theta;
        const Frame f{cr, 240 + 430.0 * panel, 340, 1};
        const dvec2 along = polar(-tilt), normal = polar(90 - tilt);
        const double w = 120, half_area = w / 2 / std::cos(rad(tilt));
        surface(f, -along * (half_area + 60), along * (half_area + 60), -normal);
        line(f, -along * half_area, along * half_area, kReflected, 6);
        for (int k = 0; k <= 6; k++) {
            const double x = -w / 2 + w * k / 6;
            const double y = -x * std::tan(rad(tilt));  // where the ray meets the surface
            arrow(f, {x, 230}, {x, y}, kToLight, "", 1.6);
        }
        if (panel == 1) {  // in (a) L is N
            arrow(f, {0, 0}, {0, 150}, kToLight, "L");
            angle(f, {0, 0}, normal, {0, 1}, 60, kToLight, "θ");
        }
        arrow(f, {0, 0}, normal * 150.0, kNormal, panel == 1 ? "N" : "N = L");
        label(f, panel == 0 ? "(a)" : "(b)", {0, -120}, 17);
    }
}

void specular_lobes(cairo_t *cr) {
    page(cr, "Superfícies brilhantes e foscas: o campo da reflexão especular",
         {"O lóbulo cos^n_s φ em volta de R, com o pow da referência: brilhantes (n_s grande) concentram o brilho",
          "num campo menor; foscas (n_s pequeno) espalham num campo maior."});
    const float exponents[] = {65, 5};
    for (int panel = 0; panel < 2; panel++) {
        const Frame f{cr, 240 + 430.0 * panel, 420, 1};
        surface(f, {-170, 0}, {170, 0}, {0, -1});
        arrow(f, polar(135, 200), {0, 0}, kToLight, "", 2.2);
        label(f, "L", polar(135, 210), 18, 0.5, kToLight);
        arrow(f, {0, 0}, {0, 140}, kNormal, "N");
        colour(cr, kReflected);
        cairo_set_line_width(cr, 2.2);
        cairo_new_path(cr);
        for (int i = 0; i <= 180; i++) {
            const double phi = -90 + i;
            const double r = 240 * ref::pow_llvmpipe(static_cast<float>(std::cos(rad(phi))), exponents[panel]);
            const dvec2 p = f.at(polar(45 + phi, r));
            if (i == 0) cairo_move_to(cr, p.x, p.y);
            else cairo_line_to(cr, p.x, p.y);
        }
        cairo_stroke(cr);
        arrow(f, {0, 0}, polar(45, 250), kReflected, "R", 1.6);
        label(f, panel == 0 ? "brilhante: n_s = 65" : "fosca: n_s = 5", {0, -40}, 17);
    }
}

}  // namespace diagram
}  // namespace ll
