// The reference's entry into lightlab: its GL commands for the dispatch table.
#pragma once

#include "../common/runtime.h"

namespace ll::ref {

// Fills every entry of `table` with the reference's implementation.
void fill_table(GlTable &table);

}  // namespace ll::ref
