// The ranges GL 2.1 gives lighting parameters (§2.14.2, Table 2.8's
// glLight and glMaterial rows), as one rule each for every place that
// checks them: the reference's commands (GL_INVALID_VALUE), --set and the
// panel (common/teach/parameters.cpp), and the error lines (common/dispatch/gl_errors.cpp).
#pragma once

namespace ll::ref {

// GL_SPOT_CUTOFF: 0 to 90, or 180 (no spotlight).
inline bool spot_cutoff_valid(double c) { return (c >= 0 && c <= 90) || c == 180; }

}  // namespace ll::ref
