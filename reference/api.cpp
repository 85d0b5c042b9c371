// The reference's dispatch table: fill_table() puts every command implemented.h
// names into lightlab's table (each through Compiled<>, display_list.h), and
// every other entry refuses by name. The commands themselves live by GL 2.1
// chapter: api_vertex.cpp, api_transform.cpp, api_lighting.cpp,
// api_raster.cpp, api_fragment.cpp and state.cpp; the helpers they share are
// here (commands.h declares them).
#include "api.h"
#include "commands.h"

#include "display_list.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ll::ref {

Context *g_current_context = nullptr;

// The host's failure hook (config.h); without one, the sentence on stderr
// and exit status 1, as the runtime's own failures.
[[noreturn]] void fail(const std::string &sentence) {
    const Context *c = current_or_null();
    if (c && c->config.fail) c->config.fail(sentence);
    std::fprintf(stderr, "%s\n", sentence.c_str());
    std::exit(1);
}

// A GL feature the reference does not implement stops the program with a
// sentence: a silent no-op would make a wrong image look right.
[[noreturn]] void unsupported(const std::string &what) {
    fail(what + ": not implemented by the reference backend (use --backend osmesa or egl)");
}

std::string hex(GLenum e) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", e);
    return buf;
}

std::string enum_name(GLenum e) { return gl_enum_name(e); }  // the GL layer's (gl/enum_names.cpp)

// §2.6.3: most commands are errors between glBegin and glEnd. Without
// flushing: for the commands Mesa draws buffered vertices for only when
// they change the state (they call flush_vertices then).
bool outside_begin_end_unflushed(Context &c) {
    c.derived.valid = false;  // every command that checks this may change state
    if (c.in_begin_end) {
        set_error(c, GL_INVALID_OPERATION);
        return false;
    }
    return true;
}
// Most commands: Mesa draws its buffered vertices first (FLUSH_VERTICES).
bool outside_begin_end(Context &c) {
    if (!outside_begin_end_unflushed(c)) return false;
    flush_vertices(c);
    return true;
}
Light *light_for(Context &c, GLenum light) {
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) {
        set_error(c, GL_INVALID_ENUM);
        return nullptr;
    }
    return &c.lighting.lights[light - GL_LIGHT0];
}

void make_current(Context *ctx) { g_current_context = ctx; }

void set_error(Context &ctx, GLenum error) {
    if (ctx.error == GL_NO_ERROR) ctx.error = error;
}

// Every entry the reference does not implement (implemented.h lists those
// it does) refuses by name, with its entry's own signature.
// A stub has its entry's signature and uses none of its arguments.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
namespace refuse {
#define LL_GL(ret, name, params, args) \
    ret APIENTRY name params { unsupported("gl" #name); }
#include "gl_entry_points.h"
#undef LL_GL
}  // namespace refuse
#pragma GCC diagnostic pop

// glDrawArrays and glDrawElements in a list copy the array elements they
// reach (display_list.cpp).
template <> struct Compiled<&DrawArrays> {
    static inline const char *command_name = "DrawArrays";
    static inline bool compiles = true, vertex_data = true;
    static void APIENTRY call(GLenum mode, GLint first, GLsizei count) {
        Context &c = current();
        if (!compiled_only(c, vertex_data, [&] { return compile_draw_arrays(c, DrawArrays, mode, first, count); }))
            DrawArrays(mode, first, count);
    }
};
template <> struct Compiled<&DrawElements> {
    static inline const char *command_name = "DrawElements";
    static inline bool compiles = true, vertex_data = true;
    static void APIENTRY call(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices) {
        Context &c = current();
        if (!compiled_only(c, vertex_data,
                           [&] { return compile_draw_elements(c, DrawElements, mode, count, type, indices); }))
            DrawElements(mode, count, type, indices);
    }
};

// glBitmap in a list keeps its bits as the unpack state gave them then
// (api_raster.cpp).
std::function<void()> compile_bitmap(Context &c, GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xmove,
                                     GLfloat ymove, const GLubyte *bits);
template <> struct Compiled<&Bitmap> {
    static inline const char *command_name = "Bitmap";
    static inline bool compiles = true, vertex_data = false;
    static void APIENTRY call(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym, const GLubyte *b) {
        Context &c = current();
        if (!compiled_only(c, vertex_data, [&] { return compile_bitmap(c, w, h, xo, yo, xm, ym, b); }))
            Bitmap(w, h, xo, yo, xm, ym, b);
    }
};

void fill_table(GlTable &t) {
#define LL_GL(ret, name, params, args) t.name = refuse::name;
#include "gl_entry_points.h"
#undef LL_GL
#define LL_REF(name)                                                     \
    Compiled<&name>::command_name = #name;                               \
    Compiled<&name>::compiles = compiled_into_lists(#name);             \
    Compiled<&name>::vertex_data = vertex_data_in_lists(#name);         \
    t.name = Compiled<&name>::call;
#include "implemented.h"
#undef LL_REF
}

}  // namespace ll::ref

