// The reference's per-fragment and framebuffer commands (GL 2.1 §4.1-§4.2):
// clears, blending, the depth test, the write masks.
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

// ---------------------------------------------------------------- framebuffer
void APIENTRY ClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    c.color_buffer.clear_value = {std::clamp(r, 0.0f, 1.0f), std::clamp(g, 0.0f, 1.0f), std::clamp(b, 0.0f, 1.0f),
                     std::clamp(a, 0.0f, 1.0f)};
}

void APIENTRY Clear(GLbitfield mask) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (mask & ~(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) {
        set_error(c, GL_INVALID_VALUE);
        return;
    }
    flush_bitmap_cache(c);
    validate_fragment_state(c);
    clear(c, mask);
}

void APIENTRY ClearDepth(GLclampd d) {
    Context &c = current();
    if (outside_begin_end(c)) c.depth_buffer.clear_value = std::clamp(d, 0.0, 1.0);
}

namespace {

// ---------------------------------------------------------------- fragments
bool valid_blend_factor(GLenum f, bool src) {
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
        return true;
    case GL_SRC_ALPHA_SATURATE: return src;
    default: return false;
    }
}

}  // namespace

void APIENTRY BlendFunc(GLenum s, GLenum d) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (!valid_blend_factor(s, true) || !valid_blend_factor(d, true)) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.color_buffer.blend_src, s);
    set_flushing(c, c.color_buffer.blend_dst, d);
}

void APIENTRY DepthFunc(GLenum f) {
    Context &c = current();
    if (!outside_begin_end_unflushed(c)) return;
    if (f < GL_NEVER || f > GL_ALWAYS) return set_error(c, GL_INVALID_ENUM);
    set_flushing(c, c.depth_buffer.func, f);
}

// §4.1.2: the scissor rectangle; a negative size is GL_INVALID_VALUE.
void APIENTRY Scissor(GLint x, GLint y, GLsizei w, GLsizei h) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (w < 0 || h < 0) return set_error(c, GL_INVALID_VALUE);
    c.scissor.box[0] = x;
    c.scissor.box[1] = y;
    c.scissor.box[2] = w;
    c.scissor.box[3] = h;
}

// §4.1.4: the alpha test's function and its reference value, clamped to [0, 1].
void APIENTRY AlphaFunc(GLenum func, GLclampf ref) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (func < GL_NEVER || func > GL_ALWAYS) return set_error(c, GL_INVALID_ENUM);
    c.color_buffer.alpha_func = func;
    c.color_buffer.alpha_ref = std::min(1.0f, std::max(0.0f, ref));
}

// §3.10 fog: the mode, density, start, end and colour (clamped to [0, 1]).
void APIENTRY Fogfv(GLenum pname, const GLfloat *p) {
    Context &c = current();
    if (!outside_begin_end(c) || !p) return;
    switch (pname) {
    case GL_FOG_MODE: {
        const GLenum mode = static_cast<GLenum>(static_cast<GLint>(p[0]));
        if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return set_error(c, GL_INVALID_ENUM);
        c.fog.mode = mode;
        break;
    }
    case GL_FOG_DENSITY:
        if (p[0] < 0.0f) return set_error(c, GL_INVALID_VALUE);
        c.fog.density = p[0];
        break;
    case GL_FOG_START: c.fog.start = p[0]; break;
    case GL_FOG_END: c.fog.end = p[0]; break;
    case GL_FOG_INDEX: break;  // colour-index mode only
    case GL_FOG_COLOR:
        for (int k = 0; k < 4; k++) c.fog.color[k] = std::min(1.0f, std::max(0.0f, p[k]));
        break;
    default: set_error(c, GL_INVALID_ENUM);
    }
}

void APIENTRY Fogf(GLenum pname, GLfloat v) {
    if (scalar_pname_refused(pname, {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX},
                             {GL_FOG_COLOR}))
        return;
    const GLfloat p[4] = {v, 0, 0, 0};
    Fogfv(pname, p);
}

// The integer forms: a colour as int_color converts it, the rest directly.
void APIENTRY Fogiv(GLenum pname, const GLint *v) {
    if (!v) return;
    GLfloat p[4] = {0, 0, 0, 0};
    if (pname == GL_FOG_COLOR)
        for (int k = 0; k < 4; k++) p[k] = int_color(v[k]);
    else
        p[0] = static_cast<GLfloat>(v[0]);
    Fogfv(pname, p);
}

void APIENTRY Fogi(GLenum pname, GLint v) {
    if (scalar_pname_refused(pname, {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX},
                             {GL_FOG_COLOR}))
        return;
    const GLint p[4] = {v, 0, 0, 0};
    Fogiv(pname, p);
}

// §4.1.5: the stencil test's function, reference and mask; its operations
// on failing the stencil test, failing the depth test, passing both; the
// stencil write mask (§4.2.2) and clear value (§4.2.3).
void APIENTRY StencilFunc(GLenum func, GLint ref, GLuint mask) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    if (func < GL_NEVER || func > GL_ALWAYS) return set_error(c, GL_INVALID_ENUM);
    c.stencil_buffer.func = func;
    c.stencil_buffer.ref = ref;
    c.stencil_buffer.value_mask = mask;
}

void APIENTRY StencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    auto valid = [](GLenum op) {
        return op == GL_KEEP || op == GL_ZERO || op == GL_REPLACE || op == GL_INCR || op == GL_DECR ||
               op == GL_INVERT || op == GL_INCR_WRAP || op == GL_DECR_WRAP;
    };
    if (!valid(fail) || !valid(zfail) || !valid(zpass)) return set_error(c, GL_INVALID_ENUM);
    c.stencil_buffer.fail = fail;
    c.stencil_buffer.zfail = zfail;
    c.stencil_buffer.zpass = zpass;
}

void APIENTRY StencilMask(GLuint mask) {
    Context &c = current();
    if (outside_begin_end(c)) c.stencil_buffer.writemask = mask;
}

void APIENTRY ClearStencil(GLint s) {
    Context &c = current();
    if (outside_begin_end(c)) c.stencil_buffer.clear_value = s;
}

void APIENTRY DepthMask(GLboolean flag) {
    Context &c = current();
    if (outside_begin_end_unflushed(c)) set_flushing(c, c.depth_buffer.writemask, flag != GL_FALSE);
}

void APIENTRY ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
    Context &c = current();
    if (!outside_begin_end(c)) return;
    c.color_buffer.writemask[0] = r;
    c.color_buffer.writemask[1] = g;
    c.color_buffer.writemask[2] = b;
    c.color_buffer.writemask[3] = a;
}

}  // namespace ll::ref
