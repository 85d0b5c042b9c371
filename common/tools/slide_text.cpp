// slide_text.h's sub- and superscripts.
#include "slide_text.h"

#include <cctype>
#include <cstring>
#include <vector>

namespace ll {

namespace {

struct Run {
    std::string text;
    double scale, rise;  // of the font size; rise > 0 is up
    std::string marks;   // how it nests: "" on the line, "^" raised, "^_" lowered inside a raised one
};

std::vector<Run> runs(const std::string &s) {
    std::vector<Run> out;
    std::string cur;
    double scale = 1, rise = 0;
    std::string marks;
    auto flush = [&] {
        if (!cur.empty()) out.push_back({cur, scale, rise, marks});
        cur.clear();
    };
    // Where a sub- or superscript ends: a space, ',', '.', '(', ')', '=', ':',
    // ';', '/', '|' or '·' (UTF-8 C2 B7: k_a·I_a).
    auto ends_at = [&s](size_t i) {
        return i >= s.size() || std::strchr(" ,.()=:;/|", s[i]) ||
               (s[i] == '\xC2' && i + 1 < s.size() && s[i + 1] == '\xB7');
    };
    for (size_t i = 0; i < s.size(); i++) {
        const char c = s[i];
        // "I_{l,spec}": a sub- or superscript in braces runs to the '}'.
        if ((c == '_' || c == '^') && i + 1 < s.size() && s[i + 1] == '{' && s.find('}', i + 2) != std::string::npos) {
            const size_t close = s.find('}', i + 2);
            flush();
            const double outer_scale = scale, outer_rise = rise;
            const std::string outer_marks = marks;
            rise += c == '^' ? 0.45 * scale : -0.25 * scale;
            scale *= 0.7;
            marks += c;
            cur = s.substr(i + 2, close - i - 2);
            flush();
            scale = outer_scale, rise = outer_rise, marks = outer_marks;
            i = close;
            continue;
        }
        const bool next_ok = !ends_at(i + 1);
        // GL's names keep their underscores: GL_POSITION, GL_SPOT_CUTOFF.
        const bool gl_name = c == '_' && i + 2 < s.size() && std::isupper(static_cast<unsigned char>(s[i + 1])) &&
                             std::isupper(static_cast<unsigned char>(s[i + 2]));
        if ((c == '_' || c == '^') && next_ok && !gl_name) {
            flush();
            rise += c == '^' ? 0.45 * scale : -0.25 * scale;
            scale *= 0.7;
            marks += c;
            continue;
        }
        if (scale != 1 && ends_at(i)) {
            flush();
            scale = 1, rise = 0;
            marks.clear();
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

std::string html_escaped(const std::string &text) {
    std::string out;
    for (char c : text) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string slide_text_html(const std::string &text) {
    std::string out, open;  // open: the marks of the tags open now
    auto tag = [](char mark, bool closing) {
        return std::string(closing ? "</" : "<") + (mark == '^' ? "sup>" : "sub>");
    };
    for (const Run &r : runs(text)) {
        size_t common = 0;
        while (common < open.size() && common < r.marks.size() && open[common] == r.marks[common]) common++;
        while (open.size() > common) {
            out += tag(open.back(), true);
            open.pop_back();
        }
        for (size_t k = common; k < r.marks.size(); k++) {
            out += tag(r.marks[k], false);
            open += r.marks[k];
        }
        out += html_escaped(r.text);
    }
    while (!open.empty()) {
        out += tag(open.back(), true);
        open.pop_back();
    }
    return out;
}

}  // namespace ll
