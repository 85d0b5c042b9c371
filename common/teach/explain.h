// --explain in the runtime (explain.cpp): what the program's frames and
// draw calls tell the explanation, and its report.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace ll {

// --explain (explain.cpp): the program's glBegin calls counted in the frame;
// each frame's records start again; the explanation of the last frame,
// on the reference (from its records) or on a Mesa backend (from a second
// run on the reference, with Mesa's pixel compared).
struct Options;
int explain_begin_count();
void explain_frame_start();
void explain_report_reference(const Options &o, const Image &frame);
void explain_report_mesa(const Options &o, const char *backend, const Image &frame);
// --explain: the draw call the vertices that follow come from (the
// reference keeps it with each vertex); `args` as %g numbers.
void explain_draw(const std::string &function, const std::vector<double> &args = {});

}  // namespace ll
