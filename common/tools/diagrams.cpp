// The lecture's diagrams (diagrams.h), drawn with cairo. Vector
// mathematics here is outside the bit-exact path, in double with GLM;
// where a diagram shows a curve the reference computes (the specular
// lobes), it uses the reference's own function (pow_llvmpipe).
#include "diagrams.h"

#include "base/errors.h"
#include "base/json.h"
#include "drawing.h"
#include "image/image.h"
#include "reference/float_ops.h"

#include <cairo.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace ll {

namespace {

using namespace diagram;

// ---- the pixel: what --explain-json says there.
struct AtPixel {
    dvec3 position, normal;
    struct Light {
        std::string name;
        bool positional = false;
        dvec3 light_position, L, V, H, R;
        bool spot = false;
        dvec3 spot_direction;
        double cutoff = 180, exponent = 0, f_angatten = 1;
    };
    std::vector<Light> lights;
    std::string space, call;
    int value[3] = {0, 0, 0};
};

dvec3 vec3(const Json &j) { return dvec3(j.num(0), j.num(1), j.num(2)); }

AtPixel read_pixel(const DiagramPixel &px, const std::string &what) {
    std::ifstream in(px.explain_json);
    if (!in) throw Error(kRuntimeFailure, what + ": cannot read " + px.explain_json);
    std::stringstream text;
    text << in.rdbuf();
    AtPixel a;
    try {
        const Json j = parse_json(text.str());
        for (int k = 0; k < 3; k++) a.value[k] = static_cast<int>(j["value"].num(k));
        // The fragment the pixel shows: the last one written.
        const Json *lit = nullptr;
        for (const Json &f : j["fragments"].array)
            if (f["written"].kind != Json::Null) lit = f.has("at_pixel") ? &f : nullptr;
        if (lit) {
            a.call = (*lit)["call"].string;
            const Json &p = (*lit)["at_pixel"];
            a.space = p["space"].string;
            a.position = vec3(p["position"]);
            a.normal = vec3(p["normal"]);
            for (const Json &l : p["lights"].array) {
                AtPixel::Light x;
                x.name = l["light"].string;
                x.positional = l["positional"].boolean;
                x.light_position = vec3(l["light_position"]);
                x.L = vec3(l["L"]), x.V = vec3(l["V"]), x.H = vec3(l["H"]), x.R = vec3(l["R"]);
                if (l["spot"].kind == Json::Object) {
                    x.spot = true;
                    x.spot_direction = vec3(l["spot"]["direction"]);
                    x.cutoff = l["spot"]["cutoff"].number;
                    x.exponent = l["spot"]["exponent"].number;
                    x.f_angatten = l["spot"]["f_angatten"].number;
                }
                a.lights.push_back(x);
            }
        }
    } catch (const std::runtime_error &e) {
        throw Error(kRuntimeFailure, what + ": " + px.explain_json + " is not --explain-json's (" + e.what() + ")");
    }
    if (a.call.empty())
        throw Error(kUsageError, what + ": pixel (" + std::to_string(px.x) + ", " + std::to_string(px.y) + ") of " +
                                     px.program + " has no lit triangle (pick a pixel on a lit surface)");
    if (a.lights.empty())
        throw Error(kUsageError, what + ": no light reaches pixel (" + std::to_string(px.x) + ", " +
                                     std::to_string(px.y) + ") of " + px.program);
    return a;
}

// The program's image in a box at (x, y), with the pixel marked.
void image_with_pixel(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, double x, double y, double box) {
    const Image img = read_image(px.image);
    const double w = img.width, h = img.height, s = box / std::max(w, h);
    paint_image(cr, img, x, y, s);
    // The mark: a ring and four ticks, white over black, seen on any colour.
    const double cx = x + (px.x + 0.5) * s, cy = y + (px.y + 0.5) * s;
    for (int pass = 0; pass < 2; pass++) {
        cairo_set_source_rgb(cr, pass, pass, pass);
        cairo_set_line_width(cr, pass ? 1.6 : 4);
        cairo_new_path(cr);
        cairo_arc(cr, cx, cy, 9, 0, 2 * kPi);
        cairo_stroke(cr);
        for (int k = 0; k < 4; k++) {
            const double dx = k == 0 ? 1 : k == 1 ? -1 : 0, dy = k == 2 ? 1 : k == 3 ? -1 : 0;
            cairo_move_to(cr, cx + dx * 12, cy + dy * 12);
            cairo_line_to(cr, cx + dx * 22, cy + dy * 22);
        }
        cairo_stroke(cr);
    }
    text(cr, px.program + ", pixel (" + std::to_string(px.x) + ", " + std::to_string(px.y) + "): " + a.call, x,
         y + h * s + 20, 14);
}

// A pixel diagram's two halves: the image with the pixel on the left; on
// the right the surface at the pixel, seen edge on, and the frame (N up)
// its vectors are drawn in.
Frame pixel_panel(cairo_t *cr, const DiagramPixel &px, const AtPixel &a,
                  double scale = 200) {
    image_with_pixel(cr, px, a, 30, 60, 340);
    const Frame f{cr, 650, 390, scale};
    surface(f, {-1.0, 0}, {1.0, 0}, {0, -1});
    return f;
}

// The plane of a diagram: N up, the part of L across N to the right; a
// vector's projection onto it, and the angle it leaves the plane by.
struct Plane {
    dvec3 x, y, z;
    explicit Plane(const dvec3 &n, const dvec3 &l, const dvec3 &fallback) {
        y = glm::normalize(n);
        dvec3 across = l - glm::dot(l, y) * y;
        if (glm::length(across) < 1e-9) across = fallback - glm::dot(fallback, y) * y;
        if (glm::length(across) < 1e-9) across = std::fabs(y.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
        x = glm::normalize(across - glm::dot(across, y) * y);
        z = glm::cross(x, y);
    }
    dvec2 operator()(const dvec3 &v) const { return {glm::dot(v, x), glm::dot(v, y)}; }
    double out_of_plane_degrees(const dvec3 &v) const {
        return deg(std::asin(std::min(1.0, std::fabs(glm::dot(glm::normalize(v), z)))));
    }
};

double angle_between(const dvec3 &a, const dvec3 &b) {
    return deg(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

std::string space_note(const AtPixel &a) {
    return a.space == "eye" ? "coordenadas do olho" : "coordenadas do objeto (onde a referência ilumina)";
}

// ---- the diagrams drawn from a pixel.

void phong_vectors(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string & /*what: the table's signature*/) {
    const AtPixel::Light &l = a.lights[0];
    const Plane pl(a.normal, l.L, l.V);
    const double theta = angle_between(a.normal, l.L), phi = angle_between(l.V, l.R);
    page(cr, "Reflexão especular e modelo de Phong: N, L, R e V num pixel",
         {"No ponto sob o pixel (" + space_note(a) + ", " + l.name + "): N·L = cos θ = " +
              fixed(glm::dot(a.normal, l.L), 3) + " (θ = " + fixed(theta, 1) + "°), V·R = cos φ = " +
              fixed(glm::dot(l.V, l.R), 3) + " (φ = " + fixed(phi, 1) + "°).",
          "R = N(2N·L) − L está no plano de N e L, o do desenho; V, " + fixed(pl.out_of_plane_degrees(l.V), 1) +
              "° fora dele, aparece projetado (os ângulos são os verdadeiros).",
          "I_{l,spec} = k_s·I_l·(V·R)^n_s; GL usa (N·H)^n_s (o vetor intermediário H)."});
    const Frame f = pixel_panel(cr, px, a);
    arrow(f, {0, 0}, pl(a.normal), kNormal, "N");
    arrow(f, {0, 0}, pl(l.L), kToLight, "L");
    arrow(f, {0, 0}, pl(l.R), kReflected, "R");
    arrow(f, {0, 0}, pl(l.V), kToEye, "V");
    angle(f, {0, 0}, pl(a.normal), pl(l.L), 55, kToLight, "θ");
    angle(f, {0, 0}, pl(a.normal), pl(l.R), 70, kReflected, "θ");
    angle(f, {0, 0}, pl(l.R), pl(l.V), 110, kToEye, "φ");
}

void halfway_vector(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string & /*what: the table's signature*/) {
    const AtPixel::Light &l = a.lights[0];
    const Plane pl(a.normal, l.L, l.V);
    const double alpha = angle_between(a.normal, l.H), phi = angle_between(l.V, l.R);
    page(cr, "O vetor intermediário H = (L + V)/|L + V|",
         {"No ponto sob o pixel (" + space_note(a) + ", " + l.name + "): N·H = cos α = " +
              fixed(glm::dot(a.normal, l.H), 3) + " (α = " + fixed(alpha, 1) + "°); V·R = cos φ (φ = " +
              fixed(phi, 1) + "°, φ/2 = " + fixed(phi / 2, 1) + "°).",
          "α = φ/2 só quando V é coplanar a L e R; aqui V está " + fixed(pl.out_of_plane_degrees(l.V), 1) +
              "° fora do plano de N e L (desenhado projetado, como H).",
          "GL calcula o brilho especular com (N·H)^n_s: H, não R (GL 2.1 §2.14.1)."});
    const Frame f = pixel_panel(cr, px, a);
    arrow(f, {0, 0}, pl(a.normal), kNormal, "N");
    arrow(f, {0, 0}, pl(l.L), kToLight, "L");
    arrow(f, {0, 0}, pl(l.V), kToEye, "V");
    arrow(f, {0, 0}, pl(l.H), kHalfway, "H");
    line(f, pl(l.L), pl(l.L) + pl(l.V), kGrey, 1, true);
    line(f, pl(l.V), pl(l.L) + pl(l.V), kGrey, 1, true);
    angle(f, {0, 0}, pl(a.normal), pl(l.H), 60, kHalfway, "α");
}

void reflection_vector(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string & /*what: the table's signature*/) {
    const AtPixel::Light &l = a.lights[0];
    const Plane pl(a.normal, l.L, l.V);
    const double cos_theta = glm::dot(a.normal, l.L);
    const dvec3 ncos = a.normal * cos_theta, S = ncos - l.L;
    page(cr, "O vetor de reflexão R = N(2N·L) − L",
         {"No ponto sob o pixel (" + space_note(a) + ", " + l.name + "): N·L = cos θ = " +
              fixed(cos_theta, 3) + "; S = N cos θ − L, R = N cos θ + S.",
          "R = (" + fixed(l.R.x, 3) + ", " + fixed(l.R.y, 3) + ", " + fixed(l.R.z, 3) +
              "), unitário: |R| = " + fixed(glm::length(l.R), 3) + "; L, N e R estão num plano, o do desenho.",
          "O ângulo de incidência é igual ao de reflexão: θ."});
    const Frame f = pixel_panel(cr, px, a, 210);
    arrow(f, {0, 0}, pl(a.normal), kNormal, "N");
    arrow(f, {0, 0}, pl(l.L), kToLight, "L");
    arrow(f, {0, 0}, pl(l.R), kReflected, "R");
    dot(f, pl(ncos), 4, kInk);
    label(f, "N cos θ", pl(ncos) + dvec2(0.04, -0.13), 15, 0);
    arrow(f, pl(l.L), pl(ncos), kGrey, "", 2);
    arrow(f, pl(ncos), pl(ncos) + pl(S), kGrey, "", 2);
    label(f, "S", pl(l.L) + 0.5 * pl(S) + dvec2(0, 0.05), 17, 0.5, {0.4, 0.4, 0.4});
    label(f, "S", pl(ncos) + 0.5 * pl(S) + dvec2(0, 0.05), 17, 0.5, {0.4, 0.4, 0.4});
    angle(f, {0, 0}, pl(a.normal), pl(l.L), 50, kToLight, "θ");
    angle(f, {0, 0}, pl(a.normal), pl(l.R), 50, kReflected, "θ");
}

void spotlight_cone(cairo_t *cr, const DiagramPixel &px, const AtPixel &a, const std::string &what) {
    const AtPixel::Light *spot = nullptr;
    for (const AtPixel::Light &l : a.lights)
        if (l.spot && !spot) spot = &l;
    if (!spot)
        throw Error(kUsageError, what + ": no spotlight lights pixel (" + std::to_string(px.x) + ", " +
                                     std::to_string(px.y) + ") of " + px.program +
                                     " (the diagram needs GL_SPOT_CUTOFF below 180)");
    const dvec3 v_light = glm::normalize(spot->spot_direction);
    const dvec3 to_object = a.position - spot->light_position;
    const dvec3 v_obj = glm::normalize(to_object);
    const double alpha = angle_between(v_light, v_obj), d = glm::length(to_object);
    const double cos_alpha = glm::dot(v_light, v_obj);
    // The plane of V_light and V_obj: the axis down the page.
    const Plane pl(-v_light, v_obj, a.normal);
    const bool inside = cos_alpha >= std::cos(rad(spot->cutoff));
    page(cr, "Holofote: o cone de luz, V_light, V_obj e α",
         {spot->name + " em (" + fixed(spot->light_position.x) + ", " + fixed(spot->light_position.y) + ", " +
              fixed(spot->light_position.z) + "), θ_l = " + fixed(spot->cutoff, 1) + "°, a_l = " +
              fixed(spot->exponent, 1) + "; o ponto sob o pixel a d = " + fixed(d, 3) + " (" + space_note(a) + ").",
          "cos α = V_light·V_obj = " + fixed(cos_alpha, 3) + " (α = " + fixed(alpha, 1) + "°) " +
              (inside ? "≥" : "<") + " cos θ_l = " + fixed(std::cos(rad(spot->cutoff)), 3) + ": " +
              (inside ? "dentro do cone, f_angatten = (V_light·V_obj)^a_l = " + fixed(spot->f_angatten, 3)
                      : "fora do cone, f_angatten = 0") + ".",
          "O plano do desenho é o de V_light e V_obj."});
    image_with_pixel(cr, px, a, 30, 60, 340);
    // The cone drawn a little deeper than the object (its half-angle drawn
    // at 80° at most), scaled to fit the right half of the page.
    const double drawn_cutoff = std::min(spot->cutoff, 80.0);
    const double depth = 1.15 * d * std::max(cos_alpha, 0.2);
    const double scale = std::min(230 / (depth * std::tan(rad(drawn_cutoff))), 320 / std::max(depth, d));
    const Frame f{cr, 650, 95, scale};
    // The cone's edges, and the object's point.
    const dvec2 axis = pl(v_light), across(axis.y, -axis.x);
    const double reach = depth / std::cos(rad(drawn_cutoff));
    const double c = std::cos(rad(drawn_cutoff)), s = std::sin(rad(drawn_cutoff));
    const dvec2 e1 = (axis * c + across * s) * reach, e2 = (axis * c - across * s) * reach;
    cairo_new_path(cr);
    const dvec2 O = f.at({0, 0}), E1 = f.at(e1), E2 = f.at(e2);
    cairo_move_to(cr, O.x, O.y);
    cairo_line_to(cr, E1.x, E1.y);
    cairo_line_to(cr, E2.x, E2.y);
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 0.98, 0.85, 0.3, 0.3);
    cairo_fill(cr);
    line(f, {0, 0}, e1, {0.7, 0.55, 0.1}, 1.5, true);
    line(f, {0, 0}, e2, {0.7, 0.55, 0.1}, 1.5, true);
    lamp(f, {0, 0});
    arrow(f, {0, 0}, axis * (d * 0.55), kToLight, "V_light");
    const dvec2 p = pl(to_object);
    arrow(f, {0, 0}, p, kReflected, "");
    label(f, "V_obj", p * 0.55 + dvec2(across.x, across.y) * (-24 / scale), 17, 0.5, kReflected);
    dot(f, p, 5, kInk);
    label(f, "objeto", p + dvec2(12 / scale, -4 / scale), 15, 0);
    angle(f, {0, 0}, axis, p, 80, kReflected, "α");
    angle(f, {0, 0}, axis, e1, 130, {0.6, 0.45, 0.05}, "θ_l");
}

// ---- the schematic diagrams.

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

// Snell's law, with the slide's numbers: θ_i = 30°, η_i = 1.0, η_r = 1.61.
struct Snell {
    double eta_i = 1.0, eta_r = 1.61, theta_i = 30;
    double theta_r() const { return deg(std::asin(eta_i / eta_r * std::sin(rad(theta_i)))); }
};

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

struct Kind {
    bool pixel;
    void (*schematic)(cairo_t *);
    void (*from_pixel)(cairo_t *, const DiagramPixel &, const AtPixel &, const std::string &);
};

const std::map<std::string, Kind> &kinds() {
    static const std::map<std::string, Kind> k = {
        {"phong-vectors", {true, nullptr, phong_vectors}},
        {"halfway-vector", {true, nullptr, halfway_vector}},
        {"reflection-vector", {true, nullptr, reflection_vector}},
        {"spotlight-cone", {true, nullptr, spotlight_cone}},
        {"point-source", {false, point_source, nullptr}},
        {"distant-source", {false, distant_source, nullptr}},
        {"warn-model", {false, warn_model, nullptr}},
        {"reflection-kinds", {false, reflection_kinds, nullptr}},
        {"lambert-area", {false, lambert_area, nullptr}},
        {"diffuse-incidence", {false, diffuse_incidence, nullptr}},
        {"specular-lobes", {false, specular_lobes, nullptr}},
        {"refraction", {false, refraction, nullptr}},
        {"refraction-slab", {false, refraction_slab, nullptr}},
        {"transparency-blend", {false, transparency_blend, nullptr}},
        {"transparent-translucent", {false, transparent_translucent, nullptr}},
        {"gouraud-normals", {false, gouraud_normals, nullptr}},
        {"gouraud-scanline", {false, gouraud_scanline, nullptr}},
        {"phong-normals", {false, phong_normals, nullptr}},
    };
    return k;
}

const Kind &find(const std::string &kind, const std::string &what) {
    auto it = kinds().find(kind);
    if (it == kinds().end()) {
        std::string valid;
        for (const std::string &k : diagram_kinds()) valid += (valid.empty() ? "" : ", ") + k;
        throw Error(kUsageError, what + ": no diagram '" + kind + "' (valid: " + valid + ")");
    }
    return it->second;
}

}  // namespace

const std::vector<std::string> &diagram_kinds() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto &k : kinds()) n.push_back(k.first);
        return n;
    }();
    return names;
}

bool diagram_needs_pixel(const std::string &kind) {
    auto it = kinds().find(kind);
    return it != kinds().end() && it->second.pixel;
}

void draw_diagram(const std::string &kind, const DiagramPixel &pixel, const std::string &path,
                  const std::string &what) {
    const Kind &k = find(kind, what);
    if (k.pixel) {
        const AtPixel at = read_pixel(pixel, what);
        write_drawing(path, kW, kH, what, [&](cairo_t *cr) { k.from_pixel(cr, pixel, at, what); });
    } else {
        write_drawing(path, kW, kH, what, [&](cairo_t *cr) { k.schematic(cr); });
    }
}

}  // namespace ll
