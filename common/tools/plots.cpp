// The lecture's plots, drawn with cairo from the reference's own functions
// (docs/ARCHITECTURE.md, shared pieces: the cos^n_s curves use the same pow the reference lights with,
// llvmpipe's exp2/log2 polynomial; the attenuation curves the same formula,
// in float as the reference computes it): PNG, SVG or PDF by the file's
// extension, the same bytes every run (the PDF's date is fixed).
#include "plots.h"

#include "base/errors.h"
#include "drawing.h"
#include "image/image.h"
#include "reference/float_ops.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <sstream>

namespace ll {

namespace {

struct Curve {
    std::string label;
    std::function<double(double)> f;
};

struct Axes {
    std::string title, x_label, y_label;
    double x0, x1, y0, y1;
    std::vector<double> x_ticks, y_ticks;
    std::vector<std::string> x_tick_labels;  // empty: the numbers
    int samples = 400;                       // each curve at samples + 1 points
};

const double kColours[][3] = {{0.12, 0.35, 0.75}, {0.85, 0.33, 0.10}, {0.20, 0.60, 0.25},
                              {0.60, 0.25, 0.65}, {0.55, 0.45, 0.10}, {0.15, 0.60, 0.65}};

std::string tick(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void draw(cairo_t *cr, double w, double h, const Axes &a, const std::vector<Curve> &curves) {
    const double left = 80, right = 190, top = 50, bottom = 60;
    const double pw = w - left - right, ph = h - top - bottom;
    auto X = [&](double x) { return left + (x - a.x0) / (a.x1 - a.x0) * pw; };
    auto Y = [&](double y) { return top + ph - (y - a.y0) / (a.y1 - a.y0) * ph; };
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    // The grid and the axes.
    cairo_set_line_width(cr, 1);
    for (size_t i = 0; i < a.x_ticks.size(); i++) {
        const double x = X(a.x_ticks[i]);
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        cairo_move_to(cr, x, top);
        cairo_line_to(cr, x, top + ph);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        draw_text(cr, i < a.x_tick_labels.size() ? a.x_tick_labels[i] : tick(a.x_ticks[i]), x, top + ph + 20, 13, 0.5);
    }
    for (double t : a.y_ticks) {
        const double y = Y(t);
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        cairo_move_to(cr, left, y);
        cairo_line_to(cr, left + pw, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        draw_text(cr, tick(t), left - 8, y + 4, 13, 1.0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_stroke(cr);
    draw_text(cr, a.title, left, top - 20, 17, 0);
    draw_text(cr, a.x_label, left + pw / 2, h - 15, 15, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 22, top + ph / 2);
    cairo_rotate(cr, -kPi / 2);
    draw_text(cr, a.y_label, 0, 0, 15, 0.5);
    cairo_restore(cr);
    // The curves, each sampled at a.samples + 1 points, and the legend.
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_clip(cr);
    for (size_t c = 0; c < curves.size(); c++) {
        const double *rgb = kColours[c % 6];
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 2.2);
        for (int i = 0; i <= a.samples; i++) {
            const double x = a.x0 + (a.x1 - a.x0) * i / a.samples;
            if (i == 0) cairo_move_to(cr, X(x), Y(curves[c].f(x)));
            else cairo_line_to(cr, X(x), Y(curves[c].f(x)));
        }
        cairo_stroke(cr);
    }
    cairo_reset_clip(cr);
    for (size_t c = 0; c < curves.size(); c++) {
        const double *rgb = kColours[c % 6];
        const double y = top + 16 + 24.0 * c;
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 2.2);
        cairo_move_to(cr, left + pw + 16, y - 5);
        cairo_line_to(cr, left + pw + 46, y - 5);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, curves[c].label, left + pw + 54, y, 14, 0);
    }
}

// "1,5,20" -> {1, 5, 20}; "1,0,0;1,0.2,0" -> two triples.
std::vector<std::vector<double>> numbers(const std::string &text, const std::string &what) {
    std::vector<std::vector<double>> out;
    std::stringstream groups(text);
    for (std::string g; std::getline(groups, g, ';');) {
        std::vector<double> v;
        std::stringstream items(g);
        for (std::string n; std::getline(items, n, ',');) {
            char *end = nullptr;
            const double d = std::strtod(n.c_str(), &end);
            if (n.empty() || *end || !std::isfinite(d)) throw Error(kUsageError, what + ": '" + n + "' is not a number");
            v.push_back(d);
        }
        out.push_back(v);
    }
    return out;
}

}  // namespace

const std::vector<std::string> &plot_kinds() {
    static const std::vector<std::string> kinds = {"cos-ns", "radial-attenuation", "lambert", "spot-attenuation",
                                                    "fresnel"};
    return kinds;
}

void draw_plot(const std::string &kind, const std::string &values, const std::string &path, const std::string &what) {
    Axes a;
    std::vector<Curve> curves;
    if (kind == "cos-ns") {
        // The slide's cos^n_s φ, 0 ≤ φ ≤ 90°, with llvmpipe's pow (the
        // reference's pow_llvmpipe, in float, as the specular term is lit).
        a = {"cos^n_s φ: o expoente especular n_s", "φ (graus)", "cos^n_s φ", 0, 90, 0, 1.02,
             {0, 15, 30, 45, 60, 75, 90}, {0, 0.25, 0.5, 0.75, 1}, {}};
        for (const auto &g : numbers(values.empty() ? "1,5,20,65,128" : values, what))
            for (double ns : g)
                curves.push_back({"n_s = " + tick(ns), [ns](double deg) {
                                      const float c = static_cast<float>(std::cos(deg * kPi / 180.0));
                                      return static_cast<double>(ref::pow_llvmpipe(std::fmax(c, 0.0f),
                                                                                   static_cast<float>(ns)));
                                  }});
    } else if (kind == "radial-attenuation") {
        // f_radatten(d) = 1/(a_0 + a_1·d + a_2·d²), in float as the reference
        // computes it (lighting.cpp: a multiply-add, then 1/t).
        a = {"Atenuação radial: f_radatten(d) = 1/(a_0 + a_1·d + a_2·d²)", "d (distância à fonte)", "f_radatten",
             0, 10, 0, 1.02, {0, 2, 4, 6, 8, 10}, {0, 0.25, 0.5, 0.75, 1}, {}};
        for (const auto &k : numbers(values.empty() ? "1,0,0;1,0.2,0;1,0,0.05;0.5,0.2,0.15" : values, what)) {
            if (k.size() != 3) throw Error(kUsageError, what + ": each curve is a_0,a_1,a_2");
            const float k0 = static_cast<float>(k[0]), k1 = static_cast<float>(k[1]), k2 = static_cast<float>(k[2]);
            curves.push_back({"a = (" + tick(k[0]) + ", " + tick(k[1]) + ", " + tick(k[2]) + ")",
                              [k0, k1, k2](double dd) {
                                  const float d = static_cast<float>(dd);
                                  const float t = (k2 * (d * d) + k1 * d) + k0;
                                  return static_cast<double>(std::fmin(1.0f / t, 1.02f));
                              }});
        }
    } else if (kind == "lambert") {
        // Lambert's law: the diffuse term max(N·L, 0) = max(cos θ, 0), θ
        // the angle of incidence, times k_d.
        a = {"Lei do cosseno de Lambert: I_l,diff = k_d·I_l·cos θ", "θ (graus)", "I_l,diff / I_l", -90, 90, 0, 1.02,
             {-90, -60, -30, 0, 30, 60, 90}, {0, 0.25, 0.5, 0.75, 1}, {}};
        for (const auto &g : numbers(values.empty() ? "1,0.6,0.3" : values, what))
            for (double kd : g)
                curves.push_back({"k_d = " + tick(kd), [kd](double deg) {
                                      return kd * std::fmax(std::cos(deg * kPi / 180.0), 0.0);
                                  }});
    } else if (kind == "spot-attenuation") {
        // f_angatten(φ) = cos^a_l φ inside the cone (cos φ > cos θ_l), 0
        // outside, as lighting.cpp computes it: llvmpipe's pow in float.
        a = {"Atenuação angular: f_angatten(φ) = cos^a_l φ dentro do cone", "φ (graus, a partir do eixo do cone)",
             "f_angatten", 0, 90, 0, 1.02, {0, 15, 30, 45, 60, 75, 90}, {0, 0.25, 0.5, 0.75, 1}, {}};
        for (const auto &k : numbers(values.empty() ? "90,0;45,0;45,2;45,10;45,50" : values, what)) {
            if (k.size() != 2 || k[0] < 0 || k[0] > 90 || k[1] < 0 || k[1] > 128)
                throw Error(kUsageError, what + ": each curve is θ_l,a_l (0 ≤ θ_l ≤ 90, 0 ≤ a_l ≤ 128)");
            const float cos_cutoff = static_cast<float>(std::cos(k[0] * kPi / 180.0));
            const float exponent = static_cast<float>(k[1]);
            curves.push_back({"θ_l = " + tick(k[0]) + "°, a_l = " + tick(k[1]), [cos_cutoff, exponent](double deg) {
                                  const float c = static_cast<float>(std::cos(deg * kPi / 180.0));
                                  return cos_cutoff < c ? static_cast<double>(ref::pow_llvmpipe(c, exponent)) : 0.0;
                              }});
        }
    } else if (kind == "fresnel") {
        // W(θ): the Fresnel reflectance of unpolarised light, the mean of
        // the s and p reflectances, for a complex index of refraction
        // n + iκ seen from air (exact, in double; κ = 0 for a dielectric).
        a = {"Coeficiente de reflexão especular W(θ) (lei de Fresnel)", "θ (ângulo de incidência, graus)", "W(θ)", 0,
             90, 0, 1.02, {0, 15, 30, 45, 60, 75, 90}, {0, 0.25, 0.5, 0.75, 1}, {}};
        for (const auto &k : numbers(values.empty() ? "0.06,3.59;0.43,2.46;1.5,0" : values, what)) {
            if (k.size() != 2 || k[0] <= 0 || k[1] < 0)
                throw Error(kUsageError, what + ": each curve is n,κ (the index n + iκ; n > 0, κ ≥ 0)");
            const std::complex<double> eta(k[0], k[1]);
            curves.push_back({"n = " + tick(k[0]) + (k[1] > 0 ? " + " + tick(k[1]) + "i" : ""), [eta](double deg) {
                                  const double t = deg * kPi / 180.0, ci = std::cos(t), si = std::sin(t);
                                  const std::complex<double> ct = std::sqrt(1.0 - si * si / (eta * eta));
                                  const double rs = std::norm((ci - eta * ct) / (ci + eta * ct));
                                  const double rp = std::norm((ct - eta * ci) / (ct + eta * ci));
                                  return (rs + rp) / 2;
                              }});
        }
    } else {
        std::string kinds;
        for (const std::string &k : plot_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
        throw Error(kUsageError, what + ": no plot '" + kind + "' (valid: " + kinds + ")");
    }
    write_drawing(path, 900, 560, what, [&](cairo_t *cr) { draw(cr, 900, 560, a, curves); });
}

void draw_profile(const std::string &image, int row, const std::string &title, const std::string &path,
                  const std::string &what) {
    const Image img = read_image(image);
    if (row < 0 || row >= img.height)
        throw Error(kUsageError, what + ": profile row " + std::to_string(row) + " is outside the image (0 to " +
                                     std::to_string(img.height - 1) + ")");
    // The row's values, a step a pixel; one curve when R = G = B.
    const int w = img.width;
    auto value = [&img, row, w](int channel) {
        return [&img, row, w, channel](double x) {
            const int column = std::min(std::max(static_cast<int>(x), 0), w - 1);
            return img.rgb[(static_cast<size_t>(row) * w + column) * 3 + channel] / 255.0;
        };
    };
    bool grey = true;
    for (int x = 0; x < w; x++) {
        const unsigned char *p = &img.rgb[(static_cast<size_t>(row) * w + x) * 3];
        grey &= p[0] == p[1] && p[1] == p[2];
    }
    Axes a{title, "x (coluna do pixel)", "valor do pixel / 255", 0, static_cast<double>(w), 0, 1.02, {},
           {0, 0.25, 0.5, 0.75, 1}, {}};
    a.samples = w;
    for (int x = 0; x <= w; x += w >= 400 ? 100 : 50) a.x_ticks.push_back(x);
    std::vector<Curve> curves;
    if (grey) curves.push_back({"R = G = B", value(0)});
    else curves = {{"R", value(0)}, {"G", value(1)}, {"B", value(2)}};
    // The image above the plot, as wide as the plot's area, so that a
    // column of the image stands over its value.
    const double plot_left = 80, plot_width = 900 - 80 - 190, plot_height = 460;
    const double s = std::min(plot_width / w, 640.0 / img.height);
    const double image_top = 20, image_height = img.height * s;
    const double total = image_top + image_height + 10 + plot_height;
    write_drawing(path, 900, total, what, [&](cairo_t *cr) {
        cairo_save(cr);
        cairo_translate(cr, 0, image_top + image_height + 10);
        draw(cr, 900, plot_height, a, curves);
        cairo_restore(cr);
        paint_image(cr, img, plot_left, image_top, s);
        // The row, marked on the image.
        cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
        cairo_set_line_width(cr, 1.5);
        const double y = image_top + (row + 0.5) * s;
        cairo_move_to(cr, plot_left - 12, y);
        cairo_line_to(cr, plot_left + w * s + 12, y);
        cairo_stroke(cr);
        draw_text(cr, "linha " + std::to_string(row), plot_left + w * s + 18, y + 5, 14, 0);
    });
}

}  // namespace ll
