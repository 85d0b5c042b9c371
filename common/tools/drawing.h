// A drawing made with cairo, written as PNG, SVG or PDF by the file's
// extension (plots.cpp, diagrams.cpp): to a temporary name, then renamed
// (docs/ARCHITECTURE.md, rule 5), the same bytes every run (the PDF's dates are fixed).
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

namespace ll {

struct Image;

// Calls `draw` on a w x h surface (PNG: pixels, SVG and PDF: points) and
// writes it to `path`. `what` starts its error sentences.
void write_drawing(const std::string &path, double w, double h, const std::string &what,
                   const std::function<void(cairo_t *)> &draw);

// Paints `image` with its top left corner at (x, y), `scale` device units
// a pixel, with a thin grey frame around it.
void paint_image(cairo_t *cr, const Image &image, double x, double y, double scale);

}  // namespace ll
