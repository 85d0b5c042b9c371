// A drawing made with cairo, written as PNG, SVG or PDF by the file's
// extension (plots.cpp, the diagrams): to a temporary name, then renamed
// (docs/ARCHITECTURE.md, rule 5), the same bytes every run (the PDF's dates are fixed).
// And the pen the plots and the diagrams draw with: the slides' text at an
// alignment, and the diagrams' page, vectors, angles and surfaces.
#pragma once

#include <cairo.h>
#include <glm/glm.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace ll {

struct Image;

constexpr double kPi = 3.14159265358979323846;

// Calls `draw` on a w x h surface (PNG: pixels, SVG and PDF: points) and
// writes it to `path`. `what` starts its error sentences.
void write_drawing(const std::string &path, double w, double h, const std::string &what,
                   const std::function<void(cairo_t *)> &draw);

// Paints `image` with its top left corner at (x, y), `scale` device units
// a pixel, with a thin grey frame around it.
void paint_image(cairo_t *cr, const Image &image, double x, double y, double scale);

// Text as the slides write it (slide_text.h), in the current colour, with
// its baseline at device y; align 0: it starts at x, 0.5: centred on x,
// 1: it ends at x.
void draw_text(cairo_t *cr, const std::string &s, double x, double y, double size, double align = 0);

// ---- the diagrams' pen (diagrams*.cpp).
namespace diagram {

using glm::dvec2;
using glm::dvec3;

// A diagram's page, in device units.
constexpr double kW = 900, kH = 560;

struct Colour {
    double r, g, b;
};
// The slide's vectors keep one colour each in every diagram.
constexpr Colour kInk{0.1, 0.1, 0.1}, kNormal{0.1, 0.1, 0.1}, kToLight{0.85, 0.42, 0.05},
    kReflected{0.12, 0.35, 0.75}, kToEye{0.15, 0.55, 0.2}, kHalfway{0.6, 0.25, 0.65}, kGrey{0.6, 0.6, 0.6},
    kSun{0.98, 0.78, 0.1}, kGlass{0.85, 0.92, 0.98};

inline double deg(double radians) { return radians * 180.0 / kPi; }
inline double rad(double degrees) { return degrees * kPi / 180.0; }
// The direction `degrees_from_x` counterclockwise from x, `length` long.
inline dvec2 polar(double degrees_from_x, double length = 1) {
    return length * dvec2(std::cos(rad(degrees_from_x)), std::sin(rad(degrees_from_x)));
}

// `v` with `digits` decimals, and no "-0.00".
std::string fixed(double v, int digits = 2);

inline void colour(cairo_t *cr, Colour c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

// draw_text in colour `c`.
void text(cairo_t *cr, const std::string &s, double x, double y, double size, double align = 0, Colour c = kInk);

// The canvas: white, the title on top and the caption below, each of its
// paragraphs wrapped at words to the page's width (four lines at most
// fit under the drawings).
void page(cairo_t *cr, const std::string &title, const std::vector<std::string> &caption);

// Diagram units, y up, onto the device.
struct Frame {
    cairo_t *cr;
    double ox, oy, s;
    dvec2 at(dvec2 p) const { return {ox + s * p.x, oy - s * p.y}; }
};

void line(const Frame &f, dvec2 a, dvec2 b, Colour c, double width = 2, bool dashed = false);
// An arrow from a to b, its label just beyond the tip (kept off the
// labels already on the page).
void arrow(const Frame &f, dvec2 a, dvec2 b, Colour c, const std::string &label = "", double width = 2.5,
           double size = 18);
// The angle from direction u to direction v (diagram units) at c, an arc
// of radius r (device), its label outside the arc's middle.
void angle(const Frame &f, dvec2 c, dvec2 u, dvec2 v, double r, Colour col, const std::string &label,
           double size = 17);
void dot(const Frame &f, dvec2 p, double r, Colour c);
void label(const Frame &f, const std::string &s, dvec2 p, double size = 16, double align = 0.5, Colour c = kInk);
// A surface seen edge on: a line from a to b, hatched on the side `below`.
void surface(const Frame &f, dvec2 a, dvec2 b, dvec2 below);
// The source of light: a yellow disc.
void lamp(const Frame &f, dvec2 p, double r = 13);

}  // namespace diagram

}  // namespace ll
