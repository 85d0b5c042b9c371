// The lecture's plots, drawn with cairo from the reference's own functions
// (DESIGN.md: the cos^n_s curves use the same pow the reference lights with,
// llvmpipe's exp2/log2 polynomial; the attenuation curves the same formula,
// in float as the reference computes it): PNG, SVG or PDF by the file's
// extension, the same bytes every run (the PDF's date is fixed).
#include "plots.h"

#include "runtime.h"
#include "slide_text.h"
#include "../reference/float_ops.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace ll {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Curve {
    std::string label;
    std::function<double(double)> f;
};

struct Axes {
    std::string title, x_label, y_label;
    double x0, x1, y0, y1;
    std::vector<double> x_ticks, y_ticks;
    std::vector<std::string> x_tick_labels;  // empty: the numbers
};

const double kColours[][3] = {{0.12, 0.35, 0.75}, {0.85, 0.33, 0.10}, {0.20, 0.60, 0.25},
                              {0.60, 0.25, 0.65}, {0.55, 0.45, 0.10}, {0.15, 0.60, 0.65}};

std::string tick(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void text(cairo_t *cr, const std::string &s, double x, double y, double size, double align_x) {
    draw_slide_text(cr, s, x - align_x * slide_text_width(cr, s, size), y, size);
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
        text(cr, i < a.x_tick_labels.size() ? a.x_tick_labels[i] : tick(a.x_ticks[i]), x, top + ph + 20, 13, 0.5);
    }
    for (double t : a.y_ticks) {
        const double y = Y(t);
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        cairo_move_to(cr, left, y);
        cairo_line_to(cr, left + pw, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text(cr, tick(t), left - 8, y + 4, 13, 1.0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_stroke(cr);
    text(cr, a.title, left, top - 20, 17, 0);
    text(cr, a.x_label, left + pw / 2, h - 15, 15, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 22, top + ph / 2);
    cairo_rotate(cr, -kPi / 2);
    text(cr, a.y_label, 0, 0, 15, 0.5);
    cairo_restore(cr);
    // The curves, each sampled at 400 points, and the legend.
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_clip(cr);
    for (size_t c = 0; c < curves.size(); c++) {
        const double *rgb = kColours[c % 6];
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_set_line_width(cr, 2.2);
        for (int i = 0; i <= 400; i++) {
            const double x = a.x0 + (a.x1 - a.x0) * i / 400.0;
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
        text(cr, curves[c].label, left + pw + 54, y, 14, 0);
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
    static const std::vector<std::string> kinds = {"cos-ns", "radial-attenuation", "lambert"};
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
    } else {
        std::string kinds;
        for (const std::string &k : plot_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
        throw Error(kUsageError, what + ": no plot '" + kind + "' (valid: " + kinds + ")");
    }
    const double w = 900, h = 560;
    const std::string ext = image_extension(path);
    const std::string tmp = path + ".tmp." + ext;
    cairo_surface_t *s = nullptr;
    if (ext == "svg") {
        s = cairo_svg_surface_create(tmp.c_str(), w, h);
    } else if (ext == "pdf") {
        s = cairo_pdf_surface_create(tmp.c_str(), w, h);
        // A fixed date: two runs, the same bytes.
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "1970-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, "1970-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "lightlab");
    } else if (ext == "png") {
        s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h));
    } else {
        throw Error(kUsageError, what + ": a plot is .png, .svg or .pdf, not ." + ext);
    }
    cairo_t *cr = cairo_create(s);
    draw(cr, w, h, a, curves);
    cairo_destroy(cr);
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    if (ext == "png") {
        st = cairo_surface_write_to_png(s, tmp.c_str());
    } else {
        cairo_surface_finish(s);
        st = cairo_surface_status(s);
    }
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, what + ": cannot write " + path + " (" + cairo_status_to_string(st) + ")");
    }
}

}  // namespace ll
