// gen-stroke-fonts ROMAN_SRC MONO_SRC OUT: GLUT's stroke fonts from the X11
// PEX fonts GLUT's were made from (common/glut/fonts/Roman.src, Roman Simplex,
// proportional; Roman_M.src, the same letters monospaced; Sun Microsystems
// and the X Consortium, their permission notice in each file).
//
// A .src character is "INDEX c STROKE n CENTER x RIGHT r" followed by n
// "OPEN k (x y) ..." line strips; the proportional font ends with its
// spacing, "BEARING c L_SPACE l WIDTH w R_SPACE r" (the NCGA standard
// spacing, one line a character). GLUT's generator (strokegen) read each
// number into a float, moved a character's points and centre right by l
// and widened its advance (RIGHT) by l + r, in float, and printed every
// number with printf("%g") (six significant digits: 104.7619 becomes
// 104.762), which its table and freeglut's hold read back as floats. This
// generator does the same, so both fonts are freeglut's exactly: every
// vertex and advance (tests/trace/stroke_trace.c checks both).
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

[[noreturn]] void fail(const std::string &why) {
    std::fprintf(stderr, "gen-stroke-fonts: %s\n", why.c_str());
    std::exit(1);
}

// GLUT's rounding: "%g" of its float, then read back as a float.
float glut_value(float v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return static_cast<float>(std::strtod(buf, nullptr));
}

struct Glyph {
    bool present = false;
    float right = 0;
    float left_space = 0, right_space = 0;  // BEARING's L_SPACE and R_SPACE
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
            std::string stroke, center, right_word;
            double cx = 0, right = 0;
            if (!(s >> c >> stroke >> n >> center >> cx >> right_word) || c < 0 || c > 127)
                fail(path + ": bad line: " + line);
            g = &f.glyphs[c];
            g->present = true;
            if (!(s >> right)) fail(path + ": no RIGHT in: " + line);
            g->right = static_cast<float>(right);
            continue;
        }
        if (word == "BEARING") {
            int c = -1;
            std::string l_space, width, r_space;
            double l = 0, w = 0, r = 0;
            if (!(s >> c >> l_space >> l >> width >> w >> r_space >> r) || c < 0 || c > 127 || l_space != "L_SPACE" ||
                r_space != "R_SPACE")
                fail(path + ": bad line: " + line);
            f.glyphs[c].left_space = static_cast<float>(l);
            f.glyphs[c].right_space = static_cast<float>(r);
            g = nullptr;  // the characters are over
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

void emit(std::ostringstream &out, const std::string &name, const Font &f) {
    std::vector<float> points;
    std::vector<std::pair<int, int>> strips;  // first point, count
    out << "inline constexpr float " << name << "_height = " << std::hexfloat
        << glut_value(static_cast<float>(f.top - f.bottom))
        << std::defaultfloat << "f;\n";
    std::ostringstream chars;
    int glyphs = 0;
    for (int c = 0; c < 128; c++) {
        const Glyph &g = f.glyphs[c];
        const int first = static_cast<int>(strips.size());
        for (const auto &strip : g.strips) {
            strips.emplace_back(static_cast<int>(points.size() / 2), static_cast<int>(strip.size()));
            for (const auto &[x, y] : strip) {
                points.push_back(glut_value(static_cast<float>(x) + g.left_space));
                points.push_back(glut_value(static_cast<float>(y)));
            }
        }
        glyphs += g.present;
        chars << "    {" << (g.present ? "true" : "false") << ", " << std::hexfloat
              << (g.present ? glut_value(g.right + (g.left_space + g.right_space)) : 0.0f) << std::defaultfloat << "f, "
              << first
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
        << "\n// (do not edit: common/glut/gen_stroke_fonts.cpp says how).\n#pragma once\n\nnamespace ll::stroke {\n\n"
        << "struct StrokeStrip {\n    int first, count;  // points\n};\n"
        << "struct StrokeGlyph {\n    bool present;\n    float advance;\n    int first, count;  // strips\n};\n\n";
    emit(out, "roman", roman);
    emit(out, "mono_roman", mono);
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
