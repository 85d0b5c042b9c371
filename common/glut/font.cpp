// GLUT's bitmap fonts (glutBitmapCharacter and friends), as freeglut 3.4
// draws them: one glBitmap per character, each a cell as wide as the
// character's advance and as high as the font, with the pixel-store state
// set for the bitmap and restored after it. The cells are generated at build
// time from the X11 fonts GLUT's were made from (gen_bitmap_fonts.cpp).
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "glut_state.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace ll {
namespace {

struct BitmapFont {
    const char *name;
    int height, yorig;
    uint8_t advance[256];
    uint32_t offset[256];
    const uint8_t *bits;
};

#define LL_LIST(...) {__VA_ARGS__}
#define LL_BITMAP_FONT(handle, height, yorig, advances, offsets, bits) \
    const uint8_t handle##_bits[] = LL_LIST bits;
#include "bitmap_fonts.h"
#undef LL_BITMAP_FONT
#define LL_BITMAP_FONT(handle, height, yorig, advances, offsets, bits) \
    {#handle, height, yorig, LL_LIST advances, LL_LIST offsets, handle##_bits},
// In the order of the handles' values (glut.h): GLUT_BITMAP_9_BY_15 is 2.
const BitmapFont kFonts[] = {
#include "bitmap_fonts.h"
};
#undef LL_BITMAP_FONT
#undef LL_LIST
constexpr uintptr_t kFirstBitmapHandle = 2;

// The font a handle names; nullptr for a stroke font or any other pointer,
// with one line on stderr the first time the program passes one (freeglut
// warns at every call and draws nothing).
const BitmapFont *font_for(void *font, const char *function) {
    const uintptr_t h = reinterpret_cast<uintptr_t>(font);
    if (h >= kFirstBitmapHandle && h < kFirstBitmapHandle + sizeof kFonts / sizeof kFonts[0])
        return &kFonts[h - kFirstBitmapHandle];
    static bool warned = false;
    if (!warned) {
        warned = true;
        std::fprintf(stderr, "%s: %s: %s, so nothing is drawn (the fonts are GLUT_BITMAP_8_BY_13, ..._9_BY_15, "
                             "..._TIMES_ROMAN_10/24, ..._HELVETICA_10/12/18)\n",
                     program_name().c_str(), function,
                     h < kFirstBitmapHandle ? "a stroke font is not a bitmap font" : "not a GLUT bitmap font");
    }
    return nullptr;
}

// freeglut's pixel-store state for its bitmaps, the old state kept.
void begin_bitmaps() {
    gl.PushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    gl.PixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    gl.PixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

void draw_cell(const BitmapFont &f, unsigned char c) {
    const GLfloat advance = f.advance[c];
    gl.Bitmap(f.advance[c], f.height, 0.0f, static_cast<GLfloat>(f.yorig), advance, 0.0f, f.bits + f.offset[c]);
}

}  // namespace
}  // namespace ll

using namespace ll;

extern "C" {

void glutBitmapCharacter(void *font, int character) {
    const BitmapFont *f = font_for(font, "glutBitmapCharacter");
    if (!f || character < 1 || character > 255) return;  // freeglut: 1..255 only
    guarded([&] {
        begin_bitmaps();
        draw_cell(*f, static_cast<unsigned char>(character));
        gl.PopClientAttrib();
    });
}

// A newline moves the raster position back to the line's start and down by
// the font's height, with an empty glBitmap (freeglut's way).
void glutBitmapString(void *font, const unsigned char *string) {
    const BitmapFont *f = font_for(font, "glutBitmapString");
    if (!f || !string || !*string) return;
    guarded([&] {
        begin_bitmaps();
        int x = 0;
        for (const unsigned char *p = string; *p; p++) {
            if (*p == '\n') {
                gl.Bitmap(0, 0, 0.0f, 0.0f, static_cast<GLfloat>(-x), static_cast<GLfloat>(-f->height), nullptr);
                x = 0;
            } else {
                draw_cell(*f, *p);
                x += f->advance[*p];
            }
        }
        gl.PopClientAttrib();
    });
}

int glutBitmapWidth(void *font, int character) {
    const BitmapFont *f = font_for(font, "glutBitmapWidth");
    return f && character >= 1 && character <= 255 ? f->advance[character] : 0;
}

// The width of the longest line.
int glutBitmapLength(void *font, const unsigned char *string) {
    const BitmapFont *f = font_for(font, "glutBitmapLength");
    if (!f || !string) return 0;
    int longest = 0, line = 0;
    for (const unsigned char *p = string; *p; p++) {
        line = *p == '\n' ? 0 : line + f->advance[*p];
        longest = std::max(longest, line);
    }
    return longest;
}

int glutBitmapHeight(void *font) {
    const BitmapFont *f = font_for(font, "glutBitmapHeight");
    return f ? f->height : 0;
}

}  // extern "C"

namespace ll {
int bitmap_font_descent(void *font) {
    const BitmapFont *f = font_for(font, "glutBitmapHeight");
    return f ? f->yorig : 0;
}
}  // namespace ll
