// The reference's commands as a host calls them: a GL layer table
// (gl/gl_table.h) whose every entry is the reference's implementation, or
// refuses by name (Config::fail) where the reference has none.
#pragma once

#include "gl_table.h"

namespace ll::ref {

// Fills every entry of `table` with the reference's implementation.
void fill_table(GlTable &table);

}  // namespace ll::ref
