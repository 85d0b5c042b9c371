// The gl* functions a program links against, expanded from the one list in
// gl_entry_points.h: each notes what lightlab watches (the teaching
// assistant's warnings, --set's overrides, --explain's labels, glBegin and
// glEnd), calls the dispatch table's entry and asks for the GL error it left.
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_errors.h"
#include "dispatch/gl_warnings.h"
#include "teach/explain.h"
#include "teach/parameters.h"

#include <string>
#include <tuple>
#include <type_traits>

namespace ll {

namespace {

enum EntryIndex {
#define LL_GL(ret, name, params, args) k_##name,
#include "gl_entry_points.h"
#undef LL_GL
    k_count
};

// Nothing, for every entry but the four specialised below.
template <int Entry, typename... Args>
inline void before(Args...) {}

template <>
inline void before<k_Begin, GLenum>(GLenum mode) {
    note_begin(mode);
}

template <>
inline void before<k_Flush>() {
    note_flush();
}

template <>
inline void before<k_Finish>() {
    note_flush();
}

template <>
inline void before<k_End>() {
    note_end();
}

// What the teaching assistant's warnings watch (gl_warnings.cpp), by entry.
template <typename T, typename... R> T first_of(T v, R...) { return v; }
template <typename... A> double arg_f(int i, A... a) {
    const double v[] = {static_cast<double>(a)...};
    return v[i];
}
template <int Entry, typename... A>
inline void observe(A... a) {
    if constexpr (Entry == k_Enable || Entry == k_Disable) {
        ta_enable(static_cast<GLenum>(first_of(a...)), Entry == k_Enable);
    } else if constexpr (Entry == k_Normal3b || Entry == k_Normal3bv || Entry == k_Normal3d || Entry == k_Normal3dv ||
                         Entry == k_Normal3f || Entry == k_Normal3fv || Entry == k_Normal3i || Entry == k_Normal3iv ||
                         Entry == k_Normal3s || Entry == k_Normal3sv || Entry == k_NormalPointer) {
        ta_normal_given();
    } else if constexpr (Entry == k_EnableClientState) {
        if (static_cast<GLenum>(first_of(a...)) == GL_NORMAL_ARRAY) ta_normal_given();
    } else if constexpr (Entry == k_MatrixMode) {
        ta_matrix_mode(static_cast<GLenum>(first_of(a...)));
    } else if constexpr (Entry == k_LoadIdentity || Entry == k_LoadMatrixf || Entry == k_LoadMatrixd) {
        ta_load();
    } else if constexpr (Entry == k_Scalef || Entry == k_Scaled) {
        ta_scale(arg_f(0, a...), arg_f(1, a...), arg_f(2, a...));
    } else if constexpr (Entry == k_PushMatrix) {
        ta_push_matrix();
    } else if constexpr (Entry == k_PopMatrix) {
        ta_pop_matrix();
    } else if constexpr (Entry == k_PushAttrib) {
        ta_push_attrib(static_cast<GLbitfield>(first_of(a...)));
    } else if constexpr (Entry == k_PopAttrib) {
        ta_pop_attrib();
    } else if constexpr (Entry == k_NewList) {
        ta_new_list(static_cast<GLenum>(arg_f(1, a...)));
    } else if constexpr (Entry == k_EndList) {
        ta_end_list();
    } else if constexpr (Entry == k_CallList || Entry == k_CallLists) {
        ta_call_list();
    } else if constexpr (Entry == k_Begin) {
        if (!inside_begin_end() && static_cast<GLenum>(first_of(a...)) <= GL_POLYGON) ta_draw(false);
    } else if constexpr (Entry == k_DrawArrays || Entry == k_DrawElements || Entry == k_Rectd || Entry == k_Rectdv ||
                         Entry == k_Rectf || Entry == k_Rectfv || Entry == k_Recti || Entry == k_Rectiv ||
                         Entry == k_Rects || Entry == k_Rectsv) {
        if (!inside_begin_end()) ta_draw(false);
    }
}

// parameters.cpp: after a program's call that set state of the table, the
// state is noted as used, and an override of it is set again.
template <size_t I, typename... A> GLenum enum_arg(A... a) {
    return static_cast<GLenum>(std::get<I>(std::tuple<A...>(a...)));
}
template <int Entry, typename... A>
inline void override_after(A... a) {
    if constexpr (Entry == k_Lightf || Entry == k_Lighti) {
        override_after_light(enum_arg<0>(a...), enum_arg<1>(a...), nullptr);
    } else if constexpr (Entry == k_Lightfv) {
        override_after_light(enum_arg<0>(a...), enum_arg<1>(a...), std::get<2>(std::tuple<A...>(a...)));
    } else if constexpr (Entry == k_Lightiv) {
        const GLint *iv = std::get<2>(std::tuple<A...>(a...));
        float v[4] = {0, 0, 0, 0};
        const GLenum pname = enum_arg<1>(a...);
        if (iv && (pname == GL_POSITION || pname == GL_SPOT_DIRECTION))
            for (int k = 0; k < (pname == GL_POSITION ? 4 : 3); k++) v[k] = static_cast<float>(iv[k]);
        override_after_light(enum_arg<0>(a...), pname, iv ? v : nullptr);
    } else if constexpr (Entry == k_Materialf || Entry == k_Materiali || Entry == k_Materialfv ||
                         Entry == k_Materialiv) {
        override_after_material(enum_arg<0>(a...), enum_arg<1>(a...));
    } else if constexpr (Entry == k_LightModelf || Entry == k_LightModeli || Entry == k_LightModelfv ||
                         Entry == k_LightModeliv) {
        override_after_light_model(enum_arg<0>(a...));
    } else if constexpr (Entry == k_ShadeModel) {
        override_after_shade_model();
    } else if constexpr (Entry == k_Enable || Entry == k_Disable) {
        override_after_capability(enum_arg<0>(a...));
    }
}

// One argument, as gl_errors.cpp formats it.
template <typename T> GlArg arg_of(T v) {
    if constexpr (std::is_pointer_v<T>) return {GlArg::Pointer, 0, 0.0};
    else if constexpr (std::is_floating_point_v<T>) return {GlArg::Float, 0, static_cast<double>(v)};
    else return {GlArg::Integer, static_cast<long long>(v), 0.0};
}

// --explain: the program's draw calls name the vertices they make
// ("glBegin(GL_QUADS) #3": the program's third glBegin of the frame).
template <int Entry, typename... A>
inline void explain_label(A... a) {
    if constexpr (Entry == k_Begin || Entry == k_DrawArrays || Entry == k_DrawElements || Entry == k_CallList ||
                  Entry == k_CallLists || Entry == k_Rectf || Entry == k_Rectd || Entry == k_Recti ||
                  Entry == k_Rects || Entry == k_Rectfv || Entry == k_Rectdv || Entry == k_Rectiv ||
                  Entry == k_Rectsv || Entry == k_Bitmap || Entry == k_DrawPixels) {
        if (!observing_calls() || inside_begin_end()) return;
        static const char *const names[] = {
#define LL_GL(ret, name, params, args) "gl" #name,
#include "gl_entry_points.h"
#undef LL_GL
        };
        static const char *const params[] = {
#define LL_GL(ret, name, params, args) #params,
#include "gl_entry_points.h"
#undef LL_GL
        };
        std::string call = call_text(names[Entry], params[Entry], {arg_of(a)...});
        if constexpr (Entry == k_Begin) call += " #" + std::to_string(explain_begin_count());
        observe_draw(call);
    }
}

// Calls the table's entry, then (outside glBegin/glEnd) asks the backend for
// an error and hands it to gl_errors.cpp; glGetError itself answers with the
// error kept there first.
template <int Entry, typename R, typename... P>
struct Checked {
    const char *name, *params;
    R(APIENTRY *entry)(P...);
    template <typename... A>
    R operator()(A... a) const {
        if constexpr (Entry == k_GetError) {
            return inside_begin_end() ? entry(a...) : take_gl_error();
        } else if constexpr (std::is_void_v<R>) {
            entry(a...);
            check(a...);
            override_after<Entry>(a...);
        } else {
            R r = entry(a...);
            check(a...);
            return r;
        }
    }
    template <typename... A>
    void check(A... a) const {
        if (inside_begin_end()) return;
        const GLenum e = gl.GetError();
        if (e != GL_NO_ERROR) gl_error_after(name, params, e, {arg_of(a)...});
    }
};
template <int Entry, typename R, typename... P>
Checked<Entry, R, P...> checked(const char *name, const char *params, R(APIENTRY *entry)(P...)) {
    return {name, params, entry};
}

}  // namespace

}  // namespace ll

// The functions a demo links against: each forwards to the table. Their
// prototypes are the ones in <GL/gl.h>.
extern "C" {
#define LL_GL(ret, name, params, args)                                    \
    ret APIENTRY gl##name params {                                        \
        ll::observe<ll::k_##name> args;                                   \
        ll::explain_label<ll::k_##name> args;                             \
        ll::before<ll::k_##name> args;                                    \
        return ll::checked<ll::k_##name>("gl" #name, #params, ll::gl.name) args; \
    }
#include "gl_entry_points.h"
#undef LL_GL
}
