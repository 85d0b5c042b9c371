// gen-stroke-fonts ROMAN_SRC MONO_SRC OUT: GLUT's stroke fonts from the X11
// PEX fonts GLUT's were made from (common/fonts/Roman.src, Roman Simplex,
// proportional; Roman_M.src, the same letters monospaced; Sun Microsystems
// and the X Consortium, their permission notice in each file).
//
// A .src character is "INDEX c STROKE n CENTER x RIGHT r" followed by n
// "OPEN k (x y) ..." line strips. GLUT keeps every number as the decimal
// printf("%g") gives (six significant digits: 104.7619 becomes 104.762)
// read back as a float; so does this generator. The monospaced font is
// freeglut's exactly. The proportional one is not: GLUT moved each of its
// characters right by a space of its own and widened its advance by another
// (8.62 and 17.1 units for '!', 11.82 and 42.72 for '1'), a table published
// only inside GLUT and freeglut. Here every character gets the same space on
// both sides, kSideBearing units (the middle of GLUT's spaces is about 6):
// the strokes are freeglut's shapes, each moved by its own constant, and the
// advances differ (tests/trace/stroke_trace.c checks both).
//
// OUT defines, for each font, its height (TOP − BOTTOM), its points, its
// strips and its 128 characters (those it has no glyph for are absent, as
// in freeglut: nothing is drawn and the width is 0).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kSideBearing = 6.0;

[[noreturn]] void fail(const std::string &why) {
    std::fprintf(stderr, "gen-stroke-fonts: %s\n", why.c_str());
    std::exit(1);
}

// GLUT's rounding: "%g", then read back as a float.
float glut_value(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return static_cast<float>(std::strtod(buf, nullptr));
}

struct Glyph {
    bool present = false;
    double right = 0;
    std::vector<std::vector<std::pair<double, double>>> strips;
};

struct Font {
    double top = 0, bottom = 0;
    Glyph glyphs[128];
};

Font parse(const std::string &path) {
    std::ifstream in(path);
    if (!in) fail(path + ": cannot read it");
    Font f;
    Glyph *g = nullptr;
    bool top = false, bottom = false;
    for (std::string line; std::getline(in, line);) {
        std::istringstream s(line);
        std::string word;
        if (!(s >> word) || word[0] == '#') continue;
        if (word == "TOP") {
            top = static_cast<bool>(s >> f.top);
            continue;
        }
        if (word == "BOTTOM") {
            bottom = static_cast<bool>(s >> f.bottom);
            continue;
        }
        if (word == "INDEX") {
            int c = -1, n = 0;
            std::string stroke, center, right;
            double cx = 0;
            if (!(s >> c >> stroke >> n >> center >> cx >> right) || c < 0 || c > 127) fail(path + ": bad line: " + line);
            g = &f.glyphs[c];
            g->present = true;
            if (!(s >> g->right)) fail(path + ": no RIGHT in: " + line);
            continue;
        }
        if (word == "OPEN") {
            if (!g) fail(path + ": a strip before any INDEX");
            g->strips.emplace_back();
        } else if (word[0] != '(' || !g || g->strips.empty()) {
            continue;  // FONTNAME, NUM_CH, PROPERTIES, (CHARSET_...) before the characters
        }
        // The points on this line: "(x y)".
        const size_t first = line.find('(');
        for (size_t at = first; at != std::string::npos && g; at = line.find('(', at + 1)) {
            double x, y;
            if (std::sscanf(line.c_str() + at, "(%lf %lf)", &x, &y) == 2) g->strips.back().emplace_back(x, y);
        }
    }
    if (!top || !bottom) fail(path + ": no TOP or BOTTOM: not a PEX font source");
    return f;
}

void emit(std::ostringstream &out, const std::string &name, const Font &f, double left, double right_space) {
    std::vector<float> points;
    std::vector<std::pair<int, int>> strips;  // first point, count
    out << "inline constexpr float " << name << "_height = " << std::hexfloat << glut_value(f.top - f.bottom)
        << std::defaultfloat << "f;\n";
    std::ostringstream chars;
    int glyphs = 0;
    for (int c = 0; c < 128; c++) {
        const Glyph &g = f.glyphs[c];
        const int first = static_cast<int>(strips.size());
        for (const auto &strip : g.strips) {
            strips.emplace_back(static_cast<int>(points.size() / 2), static_cast<int>(strip.size()));
            for (const auto &[x, y] : strip) {
                points.push_back(glut_value(x + left));
                points.push_back(glut_value(y));
            }
        }
        glyphs += g.present;
        chars << "    {" << (g.present ? "true" : "false") << ", " << std::hexfloat
              << (g.present ? glut_value(g.right + left + right_space) : 0.0f) << std::defaultfloat << "f, " << first
              << ", " << (static_cast<int>(strips.size()) - first) << "},  // " << c << "\n";
    }
    if (glyphs < 90) fail(name + ": only " + std::to_string(glyphs) + " characters: not a PEX font source");
    out << "inline constexpr float " << name << "_points[] = {\n" << std::hexfloat;
    for (size_t i = 0; i < points.size(); i += 2) out << "    " << points[i] << "f, " << points[i + 1] << "f,\n";
    out << std::defaultfloat << "};\ninline constexpr StrokeStrip " << name << "_strips[] = {\n";
    for (const auto &[first, count] : strips) out << "    {" << first << ", " << count << "},\n";
    out << "};\ninline constexpr StrokeGlyph " << name << "_glyphs[128] = {\n" << chars.str() << "};\n\n";
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: gen-stroke-fonts ROMAN_SRC MONO_SRC OUT\n");
        return 2;
    }
    const Font roman = parse(argv[1]), mono = parse(argv[2]);
    std::ostringstream out;
    out << "// Generated by gen-stroke-fonts from " << argv[1] << " and " << argv[2]
        << "\n// (do not edit: common/gen_stroke_fonts.cpp says how).\n#pragma once\n\nnamespace ll::stroke {\n\n"
        << "struct StrokeStrip {\n    int first, count;  // points\n};\n"
        << "struct StrokeGlyph {\n    bool present;\n    float advance;\n    int first, count;  // strips\n};\n\n";
    emit(out, "roman", roman, kSideBearing, kSideBearing);
    emit(out, "mono_roman", mono, 0.0, 0.0);
    out << "}  // namespace ll::stroke\n";
    const std::string tmp = std::string(argv[3]) + ".tmp";
    {
        std::ofstream o(tmp);
        o << out.str();
        if (!o.flush()) fail(tmp + ": cannot write it");
    }
    if (std::rename(tmp.c_str(), argv[3]) != 0) fail(std::string(argv[3]) + ": cannot write it");
    return 0;
}
