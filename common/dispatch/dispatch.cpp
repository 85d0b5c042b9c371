// The dispatch table, expanded from the one list in gl_entry_points.h, and
// what the exported gl* functions (exports/gl.cpp) note as calls pass.
#include "dispatch.h"
#include "base/errors.h"

#include <cstdio>
#include <tuple>
#include <cstdlib>
#include <string>
#include <type_traits>

namespace ll {

GlTable gl;

namespace {
CallObserver g_observer;  // --explain's (dispatch.h); empty: no labels
}  // namespace
void set_call_observer(CallObserver observer) { g_observer = std::move(observer); }
bool observing_calls() { return static_cast<bool>(g_observer.draw); }
void observe_draw(const std::string &call) {
    if (g_observer.draw) g_observer.draw(call);
}
void observe_new_frame() {
    if (g_observer.new_frame) g_observer.new_frame();
}

const std::vector<const char *> &gl_entry_names() {
    static const std::vector<const char *> names = {
#define LL_GL(ret, name, params, args) "gl" #name,
#include "gl_entry_points.h"
#undef LL_GL
    };
    return names;
}

namespace {

// Before a backend is up, and for entries a backend lacks, each entry is a
// function that says which call was made and why it can't run.
std::string g_missing_reason[sizeof(GlTable) / sizeof(void *)];

[[noreturn]] void missing(int index, const char *name) {
    const std::string &why = g_missing_reason[index];
    die(kRuntimeFailure,
        std::string(name) + ": " +
            (why.empty() ? "called before glutCreateWindow made a GL context "
                           "(call glutInit and glutCreateWindow first)"
                         : why));
}

enum EntryIndex {
#define LL_GL(ret, name, params, args) k_##name,
#include "gl_entry_points.h"
#undef LL_GL
    k_count
};

// A stub has its entry's signature and uses none of its arguments.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
// One stub per entry, with the entry's own signature.
#define LL_GL(ret, name, params, args) \
    ret APIENTRY missing_##name params { missing(k_##name, "gl" #name); }
#include "gl_entry_points.h"
#undef LL_GL
#pragma GCC diagnostic pop

struct InitTable {
    InitTable() {
#define LL_GL(ret, name, params, args) gl.name = missing_##name;
#include "gl_entry_points.h"
#undef LL_GL
    }
} g_init_table;

}  // namespace

void fill_gl_table(const std::string &backend,
                   const std::function<void *(const char *)> &loader) {
#define LL_GL(ret, name, params, args)                                      \
    if (void *p = loader("gl" #name)) {                                     \
        gl.name = reinterpret_cast<decltype(gl.name)>(p);                   \
    } else {                                                                \
        gl.name = missing_##name;                                           \
        g_missing_reason[k_##name] = "the " + backend +                     \
                                     " backend does not provide it (try "   \
                                     "another --backend)";                  \
    }
#include "gl_entry_points.h"
#undef LL_GL
}

void clear_new_framebuffer() {
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void set_gl_table(const GlTable &table) { gl = table; }

// ---- what the exported functions note before they call the table
namespace {
bool g_inside_begin_end = false;
bool g_end_closed_begin = false;  // the last glEnd came after an accepted glBegin
bool g_flushed = false;           // the program called glFlush or glFinish
}

bool inside_begin_end() { return g_inside_begin_end; }
void end_open_primitive() {
    if (!g_inside_begin_end) return;
    gl.End();
    g_inside_begin_end = false;
    g_end_closed_begin = true;
}
bool last_end_closed_begin() { return g_end_closed_begin; }
bool take_program_flushed() {
    const bool f = g_flushed;
    g_flushed = false;
    return f;
}

void note_begin(GLenum mode) {
    // GL accepts GL_POINTS (0) to GL_POLYGON (9), once, outside a pair.
    if (mode <= GL_POLYGON) g_inside_begin_end = true;
}
void note_end() {
    g_end_closed_begin = g_inside_begin_end;
    g_inside_begin_end = false;
}
void note_flush() { g_flushed = true; }

}  // namespace ll
