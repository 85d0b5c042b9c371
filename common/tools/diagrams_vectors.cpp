// The diagrams drawn from a real pixel of a real program (diagrams.h):
// the vectors --explain-json computes there, beside the program's image
// with the pixel marked. Vector mathematics here is outside the bit-exact
// path, in double with GLM.
#include "diagrams_kinds.h"

#include "base/errors.h"
#include "base/json.h"
#include "image/image.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ll {
namespace diagram {

namespace {

dvec3 vec3(const Json &j) { return dvec3(j.num(0), j.num(1), j.num(2)); }

}  // namespace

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

namespace {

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

}  // namespace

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
}  // namespace diagram
}  // namespace ll
