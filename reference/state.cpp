// The reference's state commands (GL 2.1 §2.5, §6, §4.3): enables, glGet*,
// glGetError, hints, glFlush/glFinish, pixel storage and glReadPixels.
// Each command has its entry's signature (commands.h); api.cpp puts them
// into the dispatch table.
#include "commands.h"

#include "display_list.h"
#include "matrix.h"
#include "pipeline.h"
#include "quirks.h"
#include "vertex.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

namespace ll::ref {

namespace {

bool *capability(Context &c, GLenum cap) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &c.lighting.lights[cap - GL_LIGHT0].enabled;
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) return &c.transform.clip_plane_enabled[cap - GL_CLIP_PLANE0];
    switch (cap) {
    case GL_LIGHTING: return &c.lighting.enabled;
    case GL_DEPTH_TEST: return &c.depth_buffer.test;
    case GL_BLEND: return &c.color_buffer.blend;
    case GL_CULL_FACE: return &c.polygon.cull_face;
    case GL_NORMALIZE: return &c.transform.normalize;
    case GL_RESCALE_NORMAL: return &c.transform.rescale_normal;
    case GL_COLOR_MATERIAL: return &c.lighting.color_material;
    case GL_DITHER: return &c.color_buffer.dither;
    case GL_SCISSOR_TEST: return &c.scissor.test;
    case GL_STENCIL_TEST: return &c.stencil_buffer.test;
    case GL_POLYGON_OFFSET_FILL: return &c.polygon.offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &c.polygon.offset_line;
    case GL_POLYGON_OFFSET_POINT: return &c.polygon.offset_point;
    case GL_ALPHA_TEST: return &c.color_buffer.alpha_test;
    case GL_FOG: return &c.fog.enabled;
    default: return nullptr;
    }
}

// Capabilities GL has and the reference does not implement.
bool known_unimplemented(GLenum cap) {
    switch (cap) {
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_LINE_SMOOTH: case GL_POINT_SMOOTH:
    case GL_POLYGON_SMOOTH: case GL_LINE_STIPPLE: case GL_POLYGON_STIPPLE:
    case GL_COLOR_LOGIC_OP: case GL_AUTO_NORMAL:
    case GL_MULTISAMPLE: case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T:
        return true;
    default:
        return false;
    }
}

void set_capability(GLenum cap, bool on) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (bool *flag = capability(c, cap)) {
        set_flushing(c, *flag, on);
        if (cap == GL_COLOR_MATERIAL) track_color_material(c);
        return;
    }
    if (known_unimplemented(cap))
        unsupported(std::string(on ? "glEnable" : "glDisable") + "(" + enum_name(cap) + ")");
    set_error(c, GL_INVALID_ENUM);
}

}  // namespace

// ---------------------------------------------------------------- capabilities
void APIENTRY Enable(GLenum cap) { set_capability(cap, true); }

void APIENTRY Disable(GLenum cap) { set_capability(cap, false); }

GLboolean APIENTRY IsEnabled(GLenum cap) {
    Context &c = current();
    if (!outside_begin_end(c)) return GL_FALSE;
    if (bool *flag = capability(c, cap)) return *flag ? GL_TRUE : GL_FALSE;
    if (cap == GL_VERTEX_ARRAY) return c.array.vertex.enabled;
    if (cap == GL_NORMAL_ARRAY) return c.array.normal.enabled;
    if (cap == GL_COLOR_ARRAY) return c.array.color.enabled;
    if (cap == GL_TEXTURE_COORD_ARRAY) return c.array.texcoord.enabled;
    if (known_unimplemented(cap)) return GL_FALSE;  // never enabled: glEnable refuses it
    set_error(c, GL_INVALID_ENUM);
    return GL_FALSE;
}

// ---------------------------------------------------------------- read back, queries
void APIENTRY Flush() { outside_begin_end(current()); }

void APIENTRY Finish() { outside_begin_end(current()); }

void APIENTRY ReadBuffer(GLenum mode) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_LEFT && mode != GL_BACK_LEFT)
        return set_error(c, GL_INVALID_ENUM);
    c.read_buffer = mode;
}

void APIENTRY ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid *pixels) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w < 0 || h < 0) return set_error(c, GL_INVALID_VALUE);
    const int comps = format == GL_RGBA ? 4 : format == GL_RGB ? 3 : format == GL_DEPTH_COMPONENT ? 1 : 0;
    if (!comps) return set_error(c, GL_INVALID_ENUM);
    if (type != GL_UNSIGNED_BYTE && type != GL_FLOAT) return set_error(c, GL_INVALID_ENUM);
    if (format == GL_DEPTH_COMPONENT && type != GL_FLOAT) unsupported("glReadPixels(GL_DEPTH_COMPONENT, non-float)");
    if (format == GL_DEPTH_COMPONENT && !c.has_depth) return set_error(c, GL_INVALID_OPERATION);
    flush_bitmap_cache(c);
    if (!pixels) return;  // as Mesa (readpix.c): nothing to write to
    const int elem = type == GL_FLOAT ? 4 : 1;
    size_t row = static_cast<size_t>(w) * comps * elem;
    const int align = c.pixel_store.pack_alignment;
    row = (row + align - 1) / align * align;
    auto *out = static_cast<uint8_t *>(pixels);
    // Only the part inside the framebuffer is written (§4.3.2: the rest is
    // undefined); in 64 bits, so that x + w near INT_MAX cannot overflow.
    const long long i0 = std::max(0LL, -static_cast<long long>(x));
    const long long i1 = std::min(static_cast<long long>(w), static_cast<long long>(c.width) - x);
    const long long j0 = std::max(0LL, -static_cast<long long>(y));
    const long long j1 = std::min(static_cast<long long>(h), static_cast<long long>(c.height) - y);
    for (long long j = j0; j < j1; j++) {
        const long long sy = c.height - 1 - (y + j);  // the stored row, from the top
        for (long long i = i0; i < i1; i++) {
            const size_t at = static_cast<size_t>(sy) * c.width + static_cast<size_t>(x + i);
            uint8_t *dst = out + static_cast<size_t>(j) * row + static_cast<size_t>(i) * comps * elem;
            if (format == GL_DEPTH_COMPONENT) {
                const float d = static_cast<float>(c.depth[at] / 16777215.0);
                std::memcpy(dst, &d, 4);
                continue;
            }
            for (int k = 0; k < comps; k++) {
                const uint8_t v = c.color[at * 4 + k];
                if (type == GL_UNSIGNED_BYTE)
                    dst[k] = v;
                else {
                    const float f = v / 255.0f;
                    std::memcpy(dst + k * 4, &f, 4);
                }
            }
        }
    }
}

void APIENTRY PixelStorei(GLenum pname, GLint v) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    switch (pname) {
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
        if (v != 1 && v != 2 && v != 4 && v != 8) return set_error(c, GL_INVALID_VALUE);
        (pname == GL_PACK_ALIGNMENT ? c.pixel_store.pack_alignment : c.pixel_store.unpack_alignment) = v;
        return;
    // The unpack state glBitmap reads (§3.7, Table 3.1).
    case GL_UNPACK_LSB_FIRST: c.pixel_store.unpack_lsb_first = v != 0; return;
    case GL_UNPACK_SWAP_BYTES: c.pixel_store.unpack_swap_bytes = v != 0; return;  // no effect on bitmaps
    case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS:
        if (v < 0) return set_error(c, GL_INVALID_VALUE);
        (pname == GL_UNPACK_ROW_LENGTH ? c.pixel_store.unpack_row_length
         : pname == GL_UNPACK_SKIP_ROWS ? c.pixel_store.unpack_skip_rows
                                        : c.pixel_store.unpack_skip_pixels) = v;
        return;
    // Packing other than the alignment, and images (glReadPixels writes
    // rows as they are): the reference keeps the defaults only.
    case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS: case GL_PACK_LSB_FIRST:
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_IMAGES: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_IMAGES:
        if (v != 0) unsupported("glPixelStorei(" + enum_name(pname) + ", " + std::to_string(v) + ")");
        return;
    default: return set_error(c, GL_INVALID_ENUM);
    }
}

GLenum APIENTRY GetError() {
    Context &c = current();
    // §2.6.3: not allowed between glBegin and glEnd. It is then an error
    // itself (kept unless one is pending), returns 0 and clears nothing.
    if (c.in_begin_end) {
        set_error(c, GL_INVALID_OPERATION);
        return GL_NO_ERROR;
    }
    const GLenum e = c.error;
    c.error = GL_NO_ERROR;
    return e;
}

namespace {

// Every glGet answers through one function returning doubles: `Answer`
// writes the values; each group of state answers for its own names.
struct Answer {
    double *out;
    int *n;
    bool put(std::initializer_list<double> v) {
        *n = 0;
        for (double d : v) out[(*n)++] = d;
        return true;
    }
    bool put4(const Vec4 &v) { return put({v[0], v[1], v[2], v[3]}); }
    bool mat(const MatrixStack &s) {
        for (int i = 0; i < 16; i++) out[i] = s.stack.back()[i];
        *n = 16;
        return true;
    }
};

// Transformation state (§2.11, §2.12): the matrices, GL_TRANSFORM_BIT, GL_VIEWPORT_BIT.
bool get_transform(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_MODELVIEW_MATRIX: return a.mat(c.modelview);
    case GL_PROJECTION_MATRIX: return a.mat(c.projection);
    case GL_TEXTURE_MATRIX: return a.mat(c.texture);
    case GL_MODELVIEW_STACK_DEPTH: return a.put({static_cast<double>(c.modelview.stack.size())});
    case GL_PROJECTION_STACK_DEPTH: return a.put({static_cast<double>(c.projection.stack.size())});
    case GL_MAX_MODELVIEW_STACK_DEPTH: return a.put({kModelviewStackDepth});
    case GL_MAX_PROJECTION_STACK_DEPTH: return a.put({kProjectionStackDepth});
    case GL_MATRIX_MODE: return a.put({static_cast<double>(c.transform.matrix_mode)});
    case GL_VIEWPORT: return a.put({double(c.viewport.rect[0]), double(c.viewport.rect[1]), double(c.viewport.rect[2]), double(c.viewport.rect[3])});
    case GL_MAX_VIEWPORT_DIMS: return a.put({16384, 16384});
    case 0x825D: return a.put({-32768, 32767});  // GL_VIEWPORT_BOUNDS_RANGE: the origin's clamp (Viewport)
    case GL_DEPTH_RANGE: return a.put({c.viewport.depth_range[0], c.viewport.depth_range[1]});
    case GL_MAX_CLIP_PLANES: return a.put({kMaxClipPlanes});
    default: return false;
    }
}

// GL_CURRENT_BIT (§2.7, §2.13).
bool get_current(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_CURRENT_COLOR: return a.put4(c.current.color);
    case GL_CURRENT_NORMAL: return a.put({c.current.normal[0], c.current.normal[1], c.current.normal[2]});
    case GL_CURRENT_TEXTURE_COORDS: return a.put4(c.current.texcoord);
    case GL_CURRENT_RASTER_POSITION: return a.put4(c.current.raster_pos);
    case GL_CURRENT_RASTER_POSITION_VALID: return a.put({c.current.raster_valid ? 1.0 : 0.0});
    case GL_CURRENT_RASTER_COLOR: return a.put4(c.current.raster_color);
    default: return false;
    }
}

// GL_LIGHTING_BIT (§2.14).
bool get_lighting(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_SHADE_MODEL: return a.put({static_cast<double>(c.lighting.shade_model)});
    case GL_MAX_LIGHTS: return a.put({kMaxLights});
    case GL_LIGHT_MODEL_AMBIENT: return a.put4(c.lighting.light_model_ambient);
    case GL_LIGHT_MODEL_LOCAL_VIEWER: return a.put({c.lighting.light_model_local_viewer ? 1.0 : 0.0});
    case GL_LIGHT_MODEL_TWO_SIDE: return a.put({c.lighting.light_model_two_side ? 1.0 : 0.0});
    case GL_LIGHT_MODEL_COLOR_CONTROL: return a.put({static_cast<double>(c.lighting.light_model_color_control)});
    case GL_COLOR_MATERIAL_FACE: return a.put({static_cast<double>(c.lighting.color_material_face)});
    case GL_COLOR_MATERIAL_PARAMETER: return a.put({static_cast<double>(c.lighting.color_material_mode)});
    default: return false;
    }
}

// GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT (§3.3-§3.5).
bool get_rasterization(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_CULL_FACE_MODE: return a.put({static_cast<double>(c.polygon.cull_face_mode)});
    case GL_FRONT_FACE: return a.put({static_cast<double>(c.polygon.front_face)});
    case GL_POLYGON_MODE: return a.put({static_cast<double>(c.polygon.mode[0]), static_cast<double>(c.polygon.mode[1])});
    case GL_LINE_WIDTH: return a.put({c.line.width});
    case GL_POINT_SIZE: return a.put({c.point.size});
    case GL_POLYGON_OFFSET_FACTOR: return a.put({c.polygon.offset_factor});
    case GL_POLYGON_OFFSET_UNITS: return a.put({c.polygon.offset_units});
    default: return false;
    }
}

// GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_SCISSOR_BIT, GL_FOG_BIT
// (§3.10, §4.1, §4.2).
bool get_per_fragment(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_DEPTH_FUNC: return a.put({static_cast<double>(c.depth_buffer.func)});
    case GL_DEPTH_WRITEMASK: return a.put({c.depth_buffer.writemask ? 1.0 : 0.0});
    case GL_COLOR_WRITEMASK:
        return a.put({double(c.color_buffer.writemask[0]), double(c.color_buffer.writemask[1]), double(c.color_buffer.writemask[2]), double(c.color_buffer.writemask[3])});
    case GL_SCISSOR_BOX: return a.put({double(c.scissor.box[0]), double(c.scissor.box[1]), double(c.scissor.box[2]), double(c.scissor.box[3])});
    case GL_ALPHA_TEST_FUNC: return a.put({static_cast<double>(c.color_buffer.alpha_func)});
    case GL_ALPHA_TEST_REF: return a.put({c.color_buffer.alpha_ref});
    case GL_BLEND_SRC: return a.put({static_cast<double>(c.color_buffer.blend_src)});
    case GL_BLEND_DST: return a.put({static_cast<double>(c.color_buffer.blend_dst)});
    case GL_COLOR_CLEAR_VALUE: return a.put4(c.color_buffer.clear_value);
    case GL_DEPTH_CLEAR_VALUE: return a.put({c.depth_buffer.clear_value});
    case GL_FOG_MODE: return a.put({double(c.fog.mode)});
    case GL_FOG_DENSITY: return a.put({c.fog.density});
    case GL_FOG_START: return a.put({c.fog.start});
    case GL_FOG_END: return a.put({c.fog.end});
    case GL_FOG_COLOR: return a.put4(c.fog.color);
    case GL_FOG_INDEX: return a.put({0});
    case GL_STENCIL_FUNC: return a.put({double(c.stencil_buffer.func)});
    case GL_STENCIL_REF: return a.put({double(c.stencil_buffer.ref)});
    case GL_STENCIL_VALUE_MASK: return a.put({double(c.stencil_buffer.value_mask)});
    case GL_STENCIL_WRITEMASK: return a.put({double(c.stencil_buffer.writemask)});
    case GL_STENCIL_FAIL: return a.put({double(c.stencil_buffer.fail)});
    case GL_STENCIL_PASS_DEPTH_FAIL: return a.put({double(c.stencil_buffer.zfail)});
    case GL_STENCIL_PASS_DEPTH_PASS: return a.put({double(c.stencil_buffer.zpass)});
    case GL_STENCIL_CLEAR_VALUE: return a.put({double(c.stencil_buffer.clear_value)});
    default: return false;
    }
}

// The framebuffer and pixel transfer (§4.2-§4.3): GL_CLIENT_PIXEL_STORE_BIT, the buffers.
bool get_pixels(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_PACK_ALIGNMENT: return a.put({double(c.pixel_store.pack_alignment)});
    case GL_UNPACK_ALIGNMENT: return a.put({double(c.pixel_store.unpack_alignment)});
    case GL_UNPACK_LSB_FIRST: return a.put({c.pixel_store.unpack_lsb_first ? 1.0 : 0.0});
    case GL_UNPACK_SWAP_BYTES: return a.put({c.pixel_store.unpack_swap_bytes ? 1.0 : 0.0});
    case GL_UNPACK_ROW_LENGTH: return a.put({double(c.pixel_store.unpack_row_length)});
    case GL_UNPACK_SKIP_ROWS: return a.put({double(c.pixel_store.unpack_skip_rows)});
    case GL_UNPACK_SKIP_PIXELS: return a.put({double(c.pixel_store.unpack_skip_pixels)});
    case GL_READ_BUFFER: return a.put({static_cast<double>(c.read_buffer)});
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS: return a.put({8});
    case GL_DEPTH_BITS: return a.put({c.has_depth ? 24.0 : 0.0});
    case GL_STENCIL_BITS: return a.put({c.has_stencil ? 8.0 : 0.0});
    case GL_DOUBLEBUFFER: return a.put({1});
    default: return false;
    }
}

// Vertex arrays (§2.8), hints (§5.6), display lists (§5.4), the attribute stacks (§6.1.14).
bool get_other(const Context &c, GLenum pname, Answer &a) {
    switch (pname) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return a.put({double(c.hint.perspective_correction)});
    case GL_POINT_SMOOTH_HINT: return a.put({double(c.hint.point_smooth)});
    case GL_LINE_SMOOTH_HINT: return a.put({double(c.hint.line_smooth)});
    case GL_POLYGON_SMOOTH_HINT: return a.put({double(c.hint.polygon_smooth)});
    case GL_FOG_HINT: return a.put({double(c.hint.fog)});
    case GL_VERTEX_ARRAY: return a.put({double(c.array.vertex.enabled)});
    case GL_NORMAL_ARRAY: return a.put({double(c.array.normal.enabled)});
    case GL_COLOR_ARRAY: return a.put({double(c.array.color.enabled)});
    case GL_TEXTURE_COORD_ARRAY: return a.put({double(c.array.texcoord.enabled)});
    case GL_LIST_INDEX: return a.put({double(c.list_index)});
    case GL_LIST_MODE: return a.put({double(c.list_mode)});
    case GL_LIST_BASE: return a.put({double(c.list.base)});
    case GL_MAX_LIST_NESTING: return a.put({64});
    case GL_ATTRIB_STACK_DEPTH: return a.put({double(c.attrib_stack.size())});
    case GL_MAX_ATTRIB_STACK_DEPTH: return a.put({16});
    case GL_CLIENT_ATTRIB_STACK_DEPTH: return a.put({double(c.client_attrib_stack.size())});
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: return a.put({16});
    default: return false;
    }
}

bool get(Context &c, GLenum pname, double *out, int *n) {
    if (pname == GL_CURRENT_COLOR || pname == GL_CURRENT_NORMAL || pname == GL_CURRENT_TEXTURE_COORDS) flush_current(c);
    Answer a{out, n};
    if (bool *flag = capability(c, pname)) return a.put({*flag ? 1.0 : 0.0});
    return get_transform(c, pname, a) || get_current(c, pname, a) || get_lighting(c, pname, a) ||
           get_rasterization(c, pname, a) || get_per_fragment(c, pname, a) || get_pixels(c, pname, a) ||
           get_other(c, pname, a);
}

}  // namespace

void APIENTRY GetDoublev(GLenum pname, GLdouble *p) {
    Context &c = current();
    double v[16];
    int n = 0;
    if (!p || !outside_begin_end(c)) return;
    if (!get(c, pname, v, &n)) return set_error(c, GL_INVALID_ENUM);
    std::copy(v, v + n, p);
}

void APIENTRY GetFloatv(GLenum pname, GLfloat *p) {
    Context &c = current();
    double v[16];
    int n = 0;
    if (!p || !outside_begin_end(c)) return;
    if (!get(c, pname, v, &n)) return set_error(c, GL_INVALID_ENUM);
    for (int i = 0; i < n; i++) p[i] = static_cast<GLfloat>(v[i]);
}

void APIENTRY GetIntegerv(GLenum pname, GLint *p) {
    Context &c = current();
    double v[16];
    int n = 0;
    if (!p || !outside_begin_end(c)) return;
    if (!get(c, pname, v, &n)) return set_error(c, GL_INVALID_ENUM);
    // §6.1.2: colours map [0,1] to the integer range; others round.
    const bool color = pname == GL_CURRENT_COLOR || pname == GL_COLOR_CLEAR_VALUE || pname == GL_LIGHT_MODEL_AMBIENT ||
                       pname == GL_ALPHA_TEST_REF;
    for (int i = 0; i < n; i++)
        p[i] = color ? static_cast<GLint>(std::lround(v[i] * 2147483647.0)) : static_cast<GLint>(std::lround(v[i]));
}

void APIENTRY GetBooleanv(GLenum pname, GLboolean *p) {
    Context &c = current();
    double v[16];
    int n = 0;
    if (!p || !outside_begin_end(c)) return;
    if (!get(c, pname, v, &n)) return set_error(c, GL_INVALID_ENUM);
    for (int i = 0; i < n; i++) p[i] = v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

const GLubyte *APIENTRY GetString(GLenum name) {
    if (!outside_begin_end(current())) return nullptr;
    switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte *>("lightlab");
    case GL_RENDERER: return reinterpret_cast<const GLubyte *>("lightlab reference (CPU, GL 2.1 fixed-function subset)");
    case GL_VERSION: return reinterpret_cast<const GLubyte *>("2.1 lightlab reference");
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte *>("");
    default: set_error(current(), GL_INVALID_ENUM); return nullptr;
    }
}

void APIENTRY GetLightfv(GLenum light, GLenum pname, GLfloat *p) {
    Context &c = current();
    if (!p || !outside_begin_end(c)) return;
    Light *l = light_for(c, light);
    if (!l) return;
    auto put4 = [&](const Vec4 &v) { std::copy(v.begin(), v.end(), p); };
    switch (pname) {
    case GL_AMBIENT: put4(l->ambient); break;
    case GL_DIFFUSE: put4(l->diffuse); break;
    case GL_SPECULAR: put4(l->specular); break;
    case GL_POSITION: put4(l->position); break;
    case GL_SPOT_DIRECTION: std::copy(l->spot_direction.begin(), l->spot_direction.begin() + 3, p); break;
    case GL_SPOT_EXPONENT: *p = l->spot_exponent; break;
    case GL_SPOT_CUTOFF: *p = l->spot_cutoff; break;
    case GL_CONSTANT_ATTENUATION: *p = l->constant_attenuation; break;
    case GL_LINEAR_ATTENUATION: *p = l->linear_attenuation; break;
    case GL_QUADRATIC_ATTENUATION: *p = l->quadratic_attenuation; break;
    default: set_error(c, GL_INVALID_ENUM);
    }
}

void APIENTRY GetMaterialfv(GLenum face, GLenum pname, GLfloat *p) {
    Context &c = current();
    if (!p || !outside_begin_end(c)) return;
    if (face != GL_FRONT && face != GL_BACK) return set_error(c, GL_INVALID_ENUM);
    const Material m = queried_material(c, face == GL_BACK ? 1 : 0);
    auto put4 = [&](const Vec4 &v) { std::copy(v.begin(), v.end(), p); };
    switch (pname) {
    case GL_AMBIENT: put4(m.ambient); break;
    case GL_DIFFUSE: put4(m.diffuse); break;
    case GL_SPECULAR: put4(m.specular); break;
    case GL_EMISSION: put4(m.emission); break;
    case GL_SHININESS: *p = m.shininess; break;
    default: set_error(c, GL_INVALID_ENUM);
    }
}

void APIENTRY Hint(GLenum target, GLenum mode) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return set_error(c, GL_INVALID_ENUM);
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: c.hint.perspective_correction = mode; break;
    case GL_POINT_SMOOTH_HINT: c.hint.point_smooth = mode; break;
    case GL_LINE_SMOOTH_HINT: c.hint.line_smooth = mode; break;
    case GL_POLYGON_SMOOTH_HINT: c.hint.polygon_smooth = mode; break;
    case GL_FOG_HINT: c.hint.fog = mode; break;
    default: set_error(c, GL_INVALID_ENUM);
    }
}

}  // namespace ll::ref
