// GLUT's stroke fonts (glutStrokeCharacter and friends), drawn as freeglut
// 3.4 draws them: each strip of a character one glBegin(GL_LINE_STRIP) with
// a glVertex2f a point (and, for glutStrokeCharacter with
// GLUT_STROKE_FONT_DRAW_JOIN_DOTS set, the same points as one
// glBegin(GL_POINTS)), then glTranslatef(advance, 0, 0). A newline in
// glutStrokeString goes back by the line's length and down by the font's
// height. The glyphs are generated at build time from the X11 PEX fonts
// GLUT's were made from, as GLUT's generator made them (gen_stroke_fonts.cpp).
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "glut_state.h"

#include "stroke_fonts.h"

#include <cstdint>
#include <cstdio>

namespace ll {
namespace {

struct StrokeFont {
    float height;
    const float *points;
    const stroke::StrokeStrip *strips;
    const stroke::StrokeGlyph *glyphs;
};

const StrokeFont kRoman{stroke::roman_height, stroke::roman_points, stroke::roman_strips, stroke::roman_glyphs};
const StrokeFont kMonoRoman{stroke::mono_roman_height, stroke::mono_roman_points, stroke::mono_roman_strips,
                            stroke::mono_roman_glyphs};

// The font a handle names (GLUT_STROKE_ROMAN is 0, GLUT_STROKE_MONO_ROMAN
// 1); nullptr for a bitmap font or any other pointer, with one line on
// stderr the first time (freeglut warns and draws nothing).
const StrokeFont *font_for(void *font, const char *function) {
    const uintptr_t h = reinterpret_cast<uintptr_t>(font);
    if (h == 0) return &kRoman;
    if (h == 1) return &kMonoRoman;
    static bool warned = false;
    if (!warned) {
        warned = true;
        std::fprintf(stderr, "%s: %s: not a GLUT stroke font, so nothing is drawn (the stroke fonts are "
                             "GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN)\n",
                     program_name().c_str(), function);
    }
    return nullptr;
}

// The glyph of character c, or nullptr where the font has none.
const stroke::StrokeGlyph *glyph(const StrokeFont &f, int c) {
    if (c < 1 || c > 127 || !f.glyphs[c].present) return nullptr;
    return &f.glyphs[c];
}

// `join_dots`: glutStrokeCharacter's GLUT_STROKE_FONT_DRAW_JOIN_DOTS
// (freeglut 3.4's glutStrokeString draws no dots, whatever the option).
void draw_glyph(const StrokeFont &f, const stroke::StrokeGlyph &g, bool join_dots) {
    for (int s = g.first; s < g.first + g.count; s++) {
        gl.Begin(GL_LINE_STRIP);
        const stroke::StrokeStrip &strip = f.strips[s];
        for (int p = strip.first; p < strip.first + strip.count; p++) gl.Vertex2f(f.points[2 * p], f.points[2 * p + 1]);
        gl.End();
        if (!join_dots) continue;
        gl.Begin(GL_POINTS);  // freeglut's round joins for wide lines
        for (int p = strip.first; p < strip.first + strip.count; p++) gl.Vertex2f(f.points[2 * p], f.points[2 * p + 1]);
        gl.End();
    }
    gl.Translatef(g.advance, 0.0f, 0.0f);
}

// The longest line's length: the sum of its advances, in float.
float length_of(const StrokeFont &f, const unsigned char *string) {
    float longest = 0, line = 0;
    for (const unsigned char *p = string; p && *p; p++) {
        if (*p == '\n') {
            line = 0;
            continue;
        }
        if (const stroke::StrokeGlyph *g = glyph(f, *p)) line += g->advance;
        if (line > longest) longest = line;
    }
    return longest;
}

int rounded(float v) { return static_cast<int>(v + 0.5f); }

}  // namespace
}  // namespace ll

using namespace ll;

extern "C" {

void glutStrokeCharacter(void *font, int character) {
    guarded([&] {
        require_window("glutStrokeCharacter");
        const StrokeFont *f = font_for(font, "glutStrokeCharacter");
        if (!f) return;
        if (const stroke::StrokeGlyph *g = glyph(*f, character)) draw_glyph(*f, *g, stroke_join_dots());
    });
}

void glutStrokeString(void *font, const unsigned char *string) {
    guarded([&] {
        require_window("glutStrokeString");
        const StrokeFont *f = font_for(font, "glutStrokeString");
        if (!f || !string) return;
        float line = 0;
        for (const unsigned char *p = string; *p; p++) {
            if (*p == '\n') {
                gl.Translatef(-line, -f->height, 0.0f);
                line = 0;
            } else if (const stroke::StrokeGlyph *g = glyph(*f, *p)) {
                draw_glyph(*f, *g, false);
                line += g->advance;
            }
        }
    });
}

GLfloat glutStrokeWidthf(void *font, int character) {
    const StrokeFont *f = font_for(font, "glutStrokeWidthf");
    const stroke::StrokeGlyph *g = f ? glyph(*f, character) : nullptr;
    return g ? g->advance : 0.0f;
}

int glutStrokeWidth(void *font, int character) {
    const StrokeFont *f = font_for(font, "glutStrokeWidth");
    const stroke::StrokeGlyph *g = f ? glyph(*f, character) : nullptr;
    return g ? rounded(g->advance) : 0;
}

GLfloat glutStrokeLengthf(void *font, const unsigned char *string) {
    const StrokeFont *f = font_for(font, "glutStrokeLengthf");
    return f ? length_of(*f, string) : 0.0f;
}

int glutStrokeLength(void *font, const unsigned char *string) {
    const StrokeFont *f = font_for(font, "glutStrokeLength");
    return f ? rounded(length_of(*f, string)) : 0;
}

GLfloat glutStrokeHeight(void *font) {
    const StrokeFont *f = font_for(font, "glutStrokeHeight");
    return f ? f->height : 0.0f;
}

}  // extern "C"
