// The reference's GL commands and the helpers they share. Every entry of
// the generated list gl_entry_points.h is declared here, in ll::ref, with
// its entry's signature; the ones implemented.h names are defined in the
// api_*.cpp files and state.cpp (by GL 2.1 chapter), and api.cpp's
// fill_table() puts them into lightlab's dispatch table. An entry declared
// and not defined is never referenced: fill_table() refuses it by name.
#pragma once

#include "context.h"
#include "pipeline.h"
#include "vertex.h"

#include "gl_table.h"

#include <string>

namespace ll::ref {

#define LL_GL(ret, name, params, args) ret APIENTRY name params;
#include "gl_entry_points.h"
#undef LL_GL

// A GL feature the reference does not implement stops the program with a
// sentence, "<what>: not implemented by the reference backend (use
// --backend osmesa or egl)": a silent no-op would make a wrong image look right.
[[noreturn]] void unsupported(const std::string &what);
std::string hex(GLenum e);
// GL's name for an enum ("GL_FOG"; gl_enum_names.h, generated from the
// registry), or its hex value when it has none.
std::string enum_name(GLenum e);

// §2.6.3: most commands are errors between glBegin and glEnd: false (and
// GL_INVALID_OPERATION) there. outside_begin_end also draws the vertices
// Mesa keeps buffered (FLUSH_VERTICES); the unflushed form is for commands
// that flush only when they change the state.
bool outside_begin_end_unflushed(Context &c);
bool outside_begin_end(Context &c);
// glLightf, glLightModelf, glMaterialf, glFogf and their integer forms take
// only the scalar parameters: false for one of `scalars`; for a vector one
// (quirk scalar-call-vector-pname) false when Mesa's quirk is on, which
// passes (v, 0, 0, 0) on; else GL_INVALID_ENUM, and true.
bool scalar_pname_refused(GLenum pname, std::initializer_list<GLenum> scalars, std::initializer_list<GLenum> vectors);
// §2.14.2: an integer colour parameter (glLightiv, glLightModeliv,
// glMaterialiv, glFogiv) maps [−2³¹, 2³¹−1] to [−1, 1]: (2c + 1)/(2³² − 1),
// divided in double.
inline GLfloat int_color(GLint c) { return static_cast<GLfloat>((2.0 * c + 1.0) / 4294967295.0); }

// A setting that flushes the buffered vertices only when it changes.
template <class T>
void set_flushing(Context &c, T &setting, const T &value) {
    if (setting != value) flush_vertices(c);
    setting = value;
}

// GL_LIGHTi's state, or nullptr with GL_INVALID_ENUM.
Light *light_for(Context &c, GLenum light);

// The glMaterial values Mesa keeps pending, applied (api_lighting.cpp):
// before a draw or glGetMaterialfv the materials first, for glGet of the
// current colour or normal the colour first.
void apply_pending_material(Context &c);
void flush_current(Context &c);
// The material glGetMaterialfv answers with: GL's, or as the target Mesa
// release answers (quirks material-at-next-draw, material-query-pending).
Material queried_material(Context &c, int face);

}  // namespace ll::ref
