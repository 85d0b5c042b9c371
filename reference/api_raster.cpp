// The reference's rasterization commands (GL 2.1 §3.3-§3.5, §3.7): culling,
// the front face, the polygon mode, line width and point size; and the
// current raster position (§2.13, glWindowPos of GL 1.4) with glBitmap, the
// two calls GLUT's bitmap text is made of.
// Each command has its entry's signature (commands.h); api.cpp puts them
// into the dispatch table.
#include "commands.h"

#include "fragment.h"

#include "display_list.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

namespace ll::ref {

// ---------------------------------------------------------------- polygons
void APIENTRY CullFace(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.polygon.cull_face_mode, mode);
}

void APIENTRY FrontFace(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (mode != GL_CW && mode != GL_CCW) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.polygon.front_face, mode);
}

void APIENTRY PolygonMode(GLenum face, GLenum mode) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
        return set_error(c, GL_INVALID_ENUM);
    if (face != GL_BACK) c.polygon.mode[0] = mode;
    if (face != GL_FRONT) c.polygon.mode[1] = mode;
}

// §3.5.5: the offset's factor and units (GL_POLYGON_OFFSET_FILL turns it on).
void APIENTRY PolygonOffset(GLfloat factor, GLfloat units) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    c.polygon.offset_factor = factor;
    c.polygon.offset_units = units;
}

void APIENTRY LineWidth(GLfloat w) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w <= 0) return set_error(c, GL_INVALID_VALUE);
    c.line.width = w;
}

void APIENTRY PointSize(GLfloat s) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (s <= 0) return set_error(c, GL_INVALID_VALUE);
    c.point.size = s;
}

// ---------------------------------------------------------------- raster position
// §2.13: the point goes through the vertex stage as a vertex would, lit
// with the current normal and colour; it is valid when inside the view
// volume and the user clip planes. Mesa (st_RasterPos) runs it through its
// draw module's vertex shader and viewport, and turns y up again: y_w =
// H − y, H the framebuffer's height.
namespace {

void raster_pos(float x, float y, float z, float w) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    apply_pending_material(c);
    VertexInput in;
    in.position = {x, y, z, w};
    std::memcpy(in.normal, c.current.normal, sizeof in.normal);
    in.color = c.current.color;
    const ProcessedVertex v = process_vertex(c, in);
    const UserClipPlanes planes(derive(c).user_planes);
    c.current.raster_valid = point_inside(v);
    if (!c.current.raster_valid) return;
    const WindowVertex wv = to_window(c, v);
    c.current.raster_pos = {wv.x, static_cast<float>(c.height) - wv.y, wv.z, v.clip[3]};
    c.current.raster_color = v.front;
    c.current.raster_distance = v.fog_coord;
}

// GL 1.4 glWindowPos: the raster position in window coordinates as given,
// z mapped into the depth range, always valid; its colour the current
// colour (no lighting).
void window_pos(float x, float y, float z) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    const float n = static_cast<float>(c.viewport.depth_range[0]), f = static_cast<float>(c.viewport.depth_range[1]);
    const float zc = std::min(1.0f, std::max(0.0f, z));
    c.current.raster_pos = {x, y, n + zc * (f - n), 1.0f};
    c.current.raster_valid = true;
    c.current.raster_distance = 0.0f;
    for (int k = 0; k < 4; k++) c.current.raster_color[k] = std::min(1.0f, std::max(0.0f, c.current.color[k]));
}

template <class T> float f(T v) { return static_cast<float>(v); }

}  // namespace

#define LL_RASTER_POS_FORMS(S, T)                                                                                 \
    void APIENTRY RasterPos2##S(T x, T y) { raster_pos(f(x), f(y), 0, 1); }                                       \
    void APIENTRY RasterPos3##S(T x, T y, T z) { raster_pos(f(x), f(y), f(z), 1); }                               \
    void APIENTRY RasterPos4##S(T x, T y, T z, T w) { raster_pos(f(x), f(y), f(z), f(w)); }                       \
    void APIENTRY RasterPos2##S##v(const T *v) { if (v) raster_pos(f(v[0]), f(v[1]), 0, 1); }                    \
    void APIENTRY RasterPos3##S##v(const T *v) { if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), 1); }              \
    void APIENTRY RasterPos4##S##v(const T *v) { if (v) raster_pos(f(v[0]), f(v[1]), f(v[2]), f(v[3])); }        \
    void APIENTRY WindowPos2##S(T x, T y) { window_pos(f(x), f(y), 0); }                                          \
    void APIENTRY WindowPos3##S(T x, T y, T z) { window_pos(f(x), f(y), f(z)); }                                  \
    void APIENTRY WindowPos2##S##v(const T *v) { if (v) window_pos(f(v[0]), f(v[1]), 0); }                       \
    void APIENTRY WindowPos3##S##v(const T *v) { if (v) window_pos(f(v[0]), f(v[1]), f(v[2])); }

LL_RASTER_POS_FORMS(s, GLshort)
LL_RASTER_POS_FORMS(i, GLint)
LL_RASTER_POS_FORMS(f, GLfloat)
LL_RASTER_POS_FORMS(d, GLdouble)
#undef LL_RASTER_POS_FORMS

// ---------------------------------------------------------------- bitmaps
// §3.7: bit (i, j) of the bitmap, row j counted from the bottom, is a
// fragment at (x_w + i, y_w + j), x_w = ⌊x_r − x_o⌋ and y_w = ⌊y_r − y_o⌋
// (Mesa adds 1e-4 before the floor), with the raster position's colour and
// depth; then the raster position moves by (x_move, y_move). Nothing is
// drawn, and it does not move, when the raster position is invalid. The
// bits are read with the unpack state (Table 3.1): rows of ⌈l/8⌉ bytes, l
// the row length or the width, padded to the alignment, after the skipped
// rows and pixels, most significant bit first unless GL_UNPACK_LSB_FIRST.
namespace {

// Where bit (i, j) of a bitmap is: the unpack state glBitmap reads it with.
struct BitmapLayout {
    long long stride, skip_rows, skip_pixels;
    bool lsb_first;
    bool bit(const GLubyte *bits, long long i, long long j) const {
        const long long b = skip_pixels + i;
        const int shift = lsb_first ? static_cast<int>(b % 8) : 7 - static_cast<int>(b % 8);
        return (bits[(skip_rows + j) * stride + b / 8] >> shift) & 1;
    }
    size_t bytes(long long h) const { return static_cast<size_t>((skip_rows + h) * stride); }
};

BitmapLayout unpack_layout(const Context &c, GLsizei w) {
    const long long row_pixels = c.pixel_store.unpack_row_length > 0 ? c.pixel_store.unpack_row_length : w;
    const long long align = c.pixel_store.unpack_alignment;
    return {((row_pixels + 7) / 8 + align - 1) / align * align, c.pixel_store.unpack_skip_rows, c.pixel_store.unpack_skip_pixels,
            c.pixel_store.unpack_lsb_first};
}

// The bits of a w x h bitmap at (x0, y0), GL's window coordinates, as
// fragments of colour `color` at raster depth z, through the per-fragment
// operations as they are set now.
void bitmap_fragments(Context &c, long long x0, long long y0, long long w, long long h, float raster_z,
                      const Vec4 &color, const std::function<bool(long long, long long)> &bit) {
    // The fragment's depth: the raster z as Mesa's bitmap quad carries it,
    // to normalized device coordinates and back through [0, 1].
    const float z = (raster_z * 2.0f - 1.0f) * 0.5f + 0.5f;
    const uint32_t depth = depth24(z);
    // §3.10: fogged from the raster distance; Mesa fogs at distance 0 (quirk
    // bitmap-fog-at-eye; the cache keeps no distance, as Mesa's needs none).
    Vec4 fogged = color;
    if (c.fog.enabled) {
        const Fog fog = fog_of(c);
        fogged = fog.apply(color, quirk(QuirkId::BitmapFogAtEye) ? 0.0f : c.current.raster_distance);
        if (quirk(QuirkId::BitmapFogAtEye) && fog.factor(0.0f) != fog.factor(c.current.raster_distance))
            quirk_applied(QuirkId::BitmapFogAtEye);
    }
    for (long long j = 0; j < h; j++) {
        const long long gy = y0 + j;
        if (gy < 0 || gy >= c.height) continue;
        for (long long i = 0; i < w; i++) {
            const long long gx = x0 + i;
            if (gx < 0 || gx >= c.width || !bit(i, j)) continue;
            fragment(c, static_cast<int>(gx), static_cast<int>(c.height - 1 - gy), depth, fogged);
        }
    }
}

// Quirk bitmap-cache: Mesa's state tracker (st_cb_bitmap.c accum_bitmap)
// collects bitmaps of one raster colour and depth (within 1e-6) that fit a
// 512x32 window, the first one centred in it vertically, and draws them as
// one at the next draw, clear, read-back or flush, or when a bitmap does not
// fit: with the per-fragment state of that moment, and a bit set twice is
// one fragment.
constexpr long long kCacheWidth = 512, kCacheHeight = 32;

bool accumulate(Context &c, long long x0, long long y0, long long w, long long h, const GLubyte *bits,
                const BitmapLayout &layout) {
    if (w > kCacheWidth || h > kCacheHeight) return false;
    Context::BitmapCache &cache = c.bitmap_cache;
    const float z = c.current.raster_pos[2];
    if (!cache.empty) {
        const long long px = x0 - cache.x, py = y0 - cache.y;
        if (px < 0 || px + w > kCacheWidth || py < 0 || py + h > kCacheHeight || cache.color != c.current.raster_color ||
            std::fabs(z - cache.z) > 1e-6f)
            flush_bitmap_cache(c);
    }
    if (cache.empty) {
        const long long py = (kCacheHeight - h) / 2;
        cache.empty = false;
        cache.x = x0;
        cache.y = y0 - py;
        cache.z = z;
        cache.color = c.current.raster_color;
        cache.bits.assign(static_cast<size_t>(kCacheWidth * kCacheHeight), 0);
    }
    const long long px = x0 - cache.x, py = y0 - cache.y;
    for (long long j = 0; j < h; j++)
        for (long long i = 0; i < w; i++)
            if (layout.bit(bits, i, j)) cache.bits[static_cast<size_t>((py + j) * kCacheWidth + px + i)] = 1;
    return true;
}

void draw_bitmap(Context &c, GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xmove, GLfloat ymove,
                 const GLubyte *bits, const BitmapLayout &layout) {
    if (!c.current.raster_valid) return;
    if (bits && w > 0 && h > 0) {
        validate_fragment_state(c);  // st_Bitmap validates first, then collects or flushes
        const float epsilon = 0.0001f;
        const double fx = std::floor(c.current.raster_pos[0] + epsilon - xo), fy = std::floor(c.current.raster_pos[1] + epsilon - yo);
        // A position beyond any framebuffer (or not a number) draws nothing;
        // the raster position still moves.
        if (std::fabs(fx) < 1e9 && std::fabs(fy) < 1e9) {
            const long long x0 = static_cast<long long>(fx), y0 = static_cast<long long>(fy);
            if (!quirk(QuirkId::BitmapCache) || !accumulate(c, x0, y0, w, h, bits, layout)) {
                flush_bitmap_cache(c);
                bitmap_fragments(c, x0, y0, w, h, c.current.raster_pos[2], c.current.raster_color,
                                 [&](long long i, long long j) { return layout.bit(bits, i, j); });
            }
        }
    }
    c.current.raster_pos[0] += xmove;
    c.current.raster_pos[1] += ymove;
}

}  // namespace

namespace {

// Swaps the context's per-fragment groups with `s`.
void swap_fragment_state(Context &c, Context::Validated &s) {
    std::swap(c.color_buffer, s.color_buffer);
    std::swap(c.depth_buffer, s.depth_buffer);
    std::swap(c.stencil_buffer, s.stencil_buffer);
    std::swap(c.scissor, s.scissor);
    std::swap(c.fog, s.fog);
}

}  // namespace

void validate_fragment_state(Context &c) {
    c.validated = {c.color_buffer, c.depth_buffer, c.stencil_buffer, c.scissor, c.fog};
}

// Mesa flushes the cache before it validates the state of the call that
// flushes it (st_draw.c prepare_draw, st_Clear): the bitmaps are drawn with
// the state validated last, at the last glBitmap or draw, not with the
// state of now (a glDisable(GL_BLEND) between the text and the draw that
// flushes it does not reach the text; a glBitmap in between does).
void flush_bitmap_cache(Context &c) {
    Context::BitmapCache &cache = c.bitmap_cache;
    if (cache.empty) return;
    Context::Validated then = c.validated;
    swap_fragment_state(c, then);
    bitmap_fragments(c, cache.x, cache.y, kCacheWidth, kCacheHeight, cache.z, cache.color,
                     [&](long long i, long long j) { return cache.bits[static_cast<size_t>(j * kCacheWidth + i)] != 0; });
    swap_fragment_state(c, then);
    cache.empty = true;
}

void APIENTRY Bitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xmove, GLfloat ymove, const GLubyte *bits) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w < 0 || h < 0) return set_error(c, GL_INVALID_VALUE);
    draw_bitmap(c, w, h, xo, yo, xmove, ymove, bits, unpack_layout(c, w));
}

// In a display list the bits are unpacked when the list is compiled (§5.4):
// the list keeps them, tightly packed, most significant bit first.
std::function<void()> compile_bitmap(Context &c, GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xmove,
                                     GLfloat ymove, const GLubyte *bits) {
    const BitmapLayout from = unpack_layout(c, w);
    const BitmapLayout packed{(std::max<long long>(w, 0) + 7) / 8, 0, 0, false};
    auto data = std::make_shared<std::vector<GLubyte>>();
    if (bits && w > 0 && h > 0) {
        data->assign(packed.bytes(h), 0);
        for (long long j = 0; j < h; j++)
            for (long long i = 0; i < w; i++)
                if (from.bit(bits, i, j)) (*data)[j * packed.stride + i / 8] |= static_cast<GLubyte>(0x80 >> (i % 8));
    }
    const bool null_bits = bits == nullptr;
    return [=] {
        Context &ctx = current();
        if (!outside_begin_end(ctx)) return;
        if (w < 0 || h < 0) return set_error(ctx, GL_INVALID_VALUE);
        draw_bitmap(ctx, w, h, xo, yo, xmove, ymove, null_bits ? nullptr : data->data(), packed);
    };
}

}  // namespace ll::ref
