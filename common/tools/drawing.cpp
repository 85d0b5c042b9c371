// drawing.h: one cairo surface per format, the write that leaves no
// partial file, and the pen of the plots and the diagrams.
#include "drawing.h"

#include "base/errors.h"
#include "image/image.h"
#include "slide_text.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace ll {

void write_drawing(const std::string &path, double w, double h, const std::string &what,
                   const std::function<void(cairo_t *)> &draw) {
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
        throw Error(kUsageError, what + ": a drawing is .png, .svg or .pdf, not ." + ext);
    }
    cairo_t *cr = cairo_create(s);
    draw(cr);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) {
        if (ext == "png") {
            st = cairo_surface_write_to_png(s, tmp.c_str());
        } else {
            cairo_surface_finish(s);
            st = cairo_surface_status(s);
        }
    }
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, what + ": cannot write " + path + " (" + cairo_status_to_string(st) + ")");
    }
}

void paint_image(cairo_t *cr, const Image &image, double x, double y, double scale) {
    const int w = image.width, h = image.height;
    cairo_surface_t *pic = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(pic);
    unsigned char *data = cairo_image_surface_get_data(pic);
    const int stride = cairo_image_surface_get_stride(pic);
    for (int row = 0; row < h; row++)
        for (int col = 0; col < w; col++) {
            const unsigned char *p = &image.rgb[(static_cast<size_t>(row) * w + col) * 3];
            auto *q = reinterpret_cast<uint32_t *>(data + static_cast<size_t>(row) * stride) + col;
            *q = (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
        }
    cairo_surface_mark_dirty(pic);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, pic, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(pic);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x, y, w * scale, h * scale);
    cairo_stroke(cr);
}

void draw_text(cairo_t *cr, const std::string &s, double x, double y, double size, double align) {
    draw_slide_text(cr, s, x - align * slide_text_width(cr, s, size), y, size);
}

namespace diagram {

namespace {

// Where this page's arrow labels went (page() clears it): arrow() keeps a
// new label off an old one.
std::vector<dvec2> g_labels;

}  // namespace

std::string fixed(double v, int digits) {
    if (std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0;  // no "-0.00"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

void text(cairo_t *cr, const std::string &s, double x, double y, double size, double align, Colour c) {
    colour(cr, c);
    draw_text(cr, s, x, y, size, align);
}

void page(cairo_t *cr, const std::string &title, const std::vector<std::string> &caption) {
    g_labels.clear();
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    text(cr, title, 30, 36, 19);
    const double size = 14, width = kW - 60;
    std::vector<std::string> lines;
    for (const std::string &paragraph : caption) {
        std::string line, word;
        std::istringstream words(paragraph);
        while (words >> word) {
            const std::string longer = line.empty() ? word : line + " " + word;
            if (!line.empty() && slide_text_width(cr, longer, size) > width) {
                lines.push_back(line);
                line = word;
            } else {
                line = longer;
            }
        }
        if (!line.empty()) lines.push_back(line);
    }
    for (size_t i = 0; i < lines.size(); i++)
        text(cr, lines[i], 30, kH - 14 - 20.0 * (lines.size() - 1 - i), size, 0, {0.25, 0.25, 0.25});
}

void line(const Frame &f, dvec2 a, dvec2 b, Colour c, double width, bool dashed) {
    const dvec2 A = f.at(a), B = f.at(b);
    colour(f.cr, c);
    cairo_set_line_width(f.cr, width);
    if (dashed) {
        const double d[] = {7, 5};
        cairo_set_dash(f.cr, d, 2, 0);
    }
    cairo_move_to(f.cr, A.x, A.y);
    cairo_line_to(f.cr, B.x, B.y);
    cairo_stroke(f.cr);
    cairo_set_dash(f.cr, nullptr, 0, 0);
}

void arrow(const Frame &f, dvec2 a, dvec2 b, Colour c, const std::string &label, double width, double size) {
    const dvec2 A = f.at(a), B = f.at(b);
    if (glm::length(B - A) < 1e-6) return;
    const dvec2 d = glm::normalize(B - A), n(-d.y, d.x);
    const double head = std::min(4 * width + 6, 0.5 * glm::length(B - A));
    colour(f.cr, c);
    cairo_set_line_width(f.cr, width);
    const dvec2 stop = B - d * (head * 0.8);
    cairo_move_to(f.cr, A.x, A.y);
    cairo_line_to(f.cr, stop.x, stop.y);
    cairo_stroke(f.cr);
    const dvec2 p1 = B - d * head + n * (head * 0.4), p2 = B - d * head - n * (head * 0.4);
    cairo_move_to(f.cr, B.x, B.y);
    cairo_line_to(f.cr, p1.x, p1.y);
    cairo_line_to(f.cr, p2.x, p2.y);
    cairo_close_path(f.cr);
    cairo_fill(f.cr);
    if (!label.empty()) {
        dvec2 t = B + d * (size * 0.95);
        // Two tips close together (V beside N): this label steps aside,
        // across its arrow, away from the other.
        for (const dvec2 &other : g_labels)
            if (glm::length(other - t) < size * 1.1) t += n * (size * (glm::dot(t - other, n) >= 0 ? 0.9 : -0.9));
        g_labels.push_back(t);
        text(f.cr, label, t.x, t.y + size * 0.35, size, 0.5, c);
    }
}

void angle(const Frame &f, dvec2 c, dvec2 u, dvec2 v, double r, Colour col, const std::string &label,
           double size) {
    const double a0 = std::atan2(u.y, u.x);
    const double d = std::remainder(std::atan2(v.y, v.x) - a0, 2 * kPi);
    const dvec2 C = f.at(c);
    colour(f.cr, col);
    cairo_set_line_width(f.cr, 1.5);
    cairo_new_path(f.cr);
    if (d > 0) cairo_arc_negative(f.cr, C.x, C.y, r, -a0, -(a0 + d));
    else cairo_arc(f.cr, C.x, C.y, r, -a0, -(a0 + d));
    cairo_stroke(f.cr);
    const double m = a0 + d / 2;
    const dvec2 t = C + dvec2(std::cos(m), -std::sin(m)) * (r + size * 0.8);
    text(f.cr, label, t.x, t.y + size * 0.35, size, 0.5, col);
}

void dot(const Frame &f, dvec2 p, double r, Colour c) {
    const dvec2 P = f.at(p);
    colour(f.cr, c);
    cairo_new_path(f.cr);
    cairo_arc(f.cr, P.x, P.y, r, 0, 2 * kPi);
    cairo_fill(f.cr);
}

void label(const Frame &f, const std::string &s, dvec2 p, double size, double align, Colour c) {
    const dvec2 P = f.at(p);
    text(f.cr, s, P.x, P.y, size, align, c);
}

void surface(const Frame &f, dvec2 a, dvec2 b, dvec2 below) {
    line(f, a, b, kInk, 3);
    const double length = glm::length(f.at(b) - f.at(a));
    const int n = static_cast<int>(length / 16);
    const dvec2 along = glm::normalize(b - a);
    const dvec2 hatch = glm::normalize(below) * (12 / f.s) - along * (8 / f.s);
    for (int i = 0; i < n; i++) {
        const dvec2 p = a + (b - a) * ((i + 0.5) / n);
        line(f, p, p + hatch, kInk, 1);
    }
}

void lamp(const Frame &f, dvec2 p, double r) {
    dot(f, p, r, kSun);
    const dvec2 P = f.at(p);
    colour(f.cr, {0.55, 0.4, 0});
    cairo_set_line_width(f.cr, 1.5);
    cairo_new_path(f.cr);
    cairo_arc(f.cr, P.x, P.y, r, 0, 2 * kPi);
    cairo_stroke(f.cr);
}

}  // namespace diagram

}  // namespace ll
