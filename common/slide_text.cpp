// slide_text.h's sub- and superscripts.
#include "slide_text.h"

#include <cstring>
#include <vector>

namespace ll {

namespace {

struct Run {
    std::string text;
    double scale, rise;  // of the font size; rise > 0 is up
};

std::vector<Run> runs(const std::string &s) {
    std::vector<Run> out;
    std::string cur;
    double scale = 1, rise = 0;
    auto flush = [&] {
        if (!cur.empty()) out.push_back({cur, scale, rise});
        cur.clear();
    };
    for (size_t i = 0; i < s.size(); i++) {
        const char c = s[i];
        const bool next_ok = i + 1 < s.size() && !std::strchr(" ,)=:;", s[i + 1]);
        if ((c == '_' || c == '^') && next_ok) {
            flush();
            rise += c == '^' ? 0.45 * scale : -0.25 * scale;
            scale *= 0.7;
            continue;
        }
        if (scale != 1 && std::strchr(" ,)=:;", c)) {
            flush();
            scale = 1, rise = 0;
        }
        cur += c;
    }
    flush();
    return out;
}

}  // namespace

double slide_text_width(cairo_t *cr, const std::string &text, double size) {
    double w = 0;
    for (const Run &r : runs(text)) {
        cairo_set_font_size(cr, size * r.scale);
        cairo_text_extents_t e;
        cairo_text_extents(cr, r.text.c_str(), &e);
        w += e.x_advance;
    }
    return w;
}

void draw_slide_text(cairo_t *cr, const std::string &text, double x, double y, double size) {
    for (const Run &r : runs(text)) {
        cairo_set_font_size(cr, size * r.scale);
        cairo_move_to(cr, x, y - r.rise * size);
        cairo_show_text(cr, r.text.c_str());
        cairo_text_extents_t e;
        cairo_text_extents(cr, r.text.c_str(), &e);
        x += e.x_advance;
    }
}

}  // namespace ll
