// The GL layer: one pointer per GL entry point of the generated list
// (gl_entry_points.h, from the Khronos registry: gl/gen_gl_entry_points.cpp),
// and GL's names for enums. The runtime's backends fill a GlTable, the
// reference fills one with its own commands (reference/api.h), and the
// exported gl* functions of common/dispatch/dispatch.cpp call through the one the
// program runs on (docs/ARCHITECTURE.md: the path of a GL call).
#pragma once

#include <GL/gl.h>

#include <string>

#ifndef APIENTRY
#define APIENTRY
#endif

namespace ll {

struct GlTable {
#define LL_GL(ret, name, params, args) ret(APIENTRY *name) params;
#include "gl_entry_points.h"
#undef LL_GL
};

// GL's name for an enum ("GL_SHININESS"), from the registry (its first
// name for the value); else 0x and four hex digits.
std::string gl_enum_name(GLenum e);

}  // namespace ll
