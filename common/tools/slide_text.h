// Text as the slides write it, drawn with cairo (DejaVu Sans): "k_d" has
// its d lowered and smaller, "cos^n_s φ" its n_s raised; a sub- or
// superscript runs to the next space, ',', '.', '(', ')', '=', ':', ';', '/',
// '|' or '·', or in braces to the '}' ("I_{l,spec}"). An '_' before two
// capitals is GL's own (GL_POSITION) and stays.
// lightlab-sweep's headers, the plots' and diagrams' labels and the gallery
// use it.
#pragma once

#include <cairo.h>

#include <string>

namespace ll {

double slide_text_width(cairo_t *cr, const std::string &text, double size);
// Draws `text` with its baseline at y, starting at x.
void draw_slide_text(cairo_t *cr, const std::string &text, double x, double y, double size);
// The same text as HTML, escaped, its sub- and superscripts <sub> and <sup>
// (lightlab-figures' gallery).
std::string slide_text_html(const std::string &text);
// `text` with HTML's &, <, > and " escaped.
std::string html_escaped(const std::string &text);

}  // namespace ll
