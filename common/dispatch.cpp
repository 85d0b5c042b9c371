// The dispatch table and the exported gl* functions, both expanded from the
// one list in gl_entry_points.h.
#include "runtime.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ll {

GlTable gl;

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

// One stub per entry, with the entry's own signature.
#define LL_GL(ret, name, params, args) \
    ret APIENTRY missing_##name params { missing(k_##name, "gl" #name); }
#include "gl_entry_points.h"
#undef LL_GL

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

void set_gl_table(const GlTable &table) { gl = table; }

// ---- what the exported functions note before they call the table
namespace {
bool g_inside_begin_end = false;
}

bool inside_begin_end() { return g_inside_begin_end; }

// Nothing, for every entry but the two specialised below.
template <int Entry, typename... Args>
inline void before(Args...) {}

template <>
inline void before<k_Begin, GLenum>(GLenum mode) {
    // GL accepts GL_POINTS (0) to GL_POLYGON (9), once, outside a pair.
    if (mode <= GL_POLYGON) g_inside_begin_end = true;
}

template <>
inline void before<k_End>() {
    g_inside_begin_end = false;
}

}  // namespace ll

// The functions a demo links against: each forwards to the table. Their
// prototypes are the ones in <GL/gl.h>.
extern "C" {
#define LL_GL(ret, name, params, args) \
    ret APIENTRY gl##name params {          \
        ll::before<ll::k_##name> args;      \
        return ll::gl.name args;            \
    }
#include "gl_entry_points.h"
#undef LL_GL
}
