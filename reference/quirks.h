// Where Mesa departs from GL 2.1, and the reference copies it so that it
// stays bit-identical with Mesa: each departure is a named quirk in one
// table (quirks.cpp). `--reference spec` turns them all off, so that a run
// shows where Mesa is wrong. What the specification leaves to the
// implementation (how a quad becomes triangles, say) is not a quirk: there
// the reference follows llvmpipe, always.
#pragma once

#include <vector>

namespace ll::ref {

enum class QuirkId {
    MaterialAtNextDraw,      // glMaterial applied again at the next draw
    ScalarCallVectorPname,   // glLightf / glMaterialf / glLightModelf take a vector pname
    LineLoopLosesVertex,     // a line loop split twice in a row loses its last vertex
    RectAsQuads,             // glRect draws GL_QUADS, not GL_POLYGON
    SignedArrayNormalization,  // signed colour/normal arrays: c / (2^(b-1) - 1), GL 4.2's rule
    BitmapCache,             // glBitmap drawn later, with the state of then
    BitmapFogAtEye,          // glBitmap fogged as if at the eye
    OffsetAnyEnable,         // filled polygons offset under any of the three offset enables
    OffsetFirstTriangle,     // a draw with an unfilled face offset as its first triangle says
};

struct Quirk {
    QuirkId id;
    const char *name;      // as the README, the report and --reference spec name it
    const char *section;   // the GL 2.1 section Mesa departs from
    const char *spec;      // what GL 2.1 says
    const char *mesa;      // what Mesa does instead
    const char *versions;  // the Mesa versions measured to do it
};

const std::vector<Quirk> &quirk_table();

// Whether the reference copies this departure (true unless --reference spec).
bool quirk(QuirkId id);
void set_follow_mesa(bool follow);

// The reference calls this where copying the departure made a difference
// (a value GL 2.1 would not have): at exit, the program then says so on
// stderr, one line a quirk, "<program>: note: ... (quirk NAME) ...", which
// --compare users read and the conformance report shows beside the run.
void quirk_applied(QuirkId id);

}  // namespace ll::ref
