// Where Mesa departs from GL 2.1, and the reference copies it so that it
// stays bit-identical with Mesa: each departure is a named quirk in one
// table (quirks.cpp), with the Mesa releases it was measured in. The
// reference copies the quirks of one Mesa release, its target: by default
// the Mesa installed on the machine (the one it is compared with),
// `--reference mesa-25.0` names one, and `--reference spec` turns them all
// off, so that a run shows where Mesa is wrong. What the specification
// leaves to the implementation (how a quad becomes triangles, how wide a
// wide point is drawn) is not a quirk: there the reference follows the
// target release's llvmpipe, always.
#pragma once

#include <string>
#include <vector>

namespace ll::ref {

// A Mesa release, as GL_VERSION names it ("4.5 (Compatibility Profile)
// Mesa 25.0.7" is 25.0).
struct MesaVersion {
    int major = 0, minor = 0;
    bool operator<(const MesaVersion &o) const { return major != o.major ? major < o.major : minor < o.minor; }
    bool operator==(const MesaVersion &o) const { return major == o.major && minor == o.minor; }
    bool operator>=(const MesaVersion &o) const { return !(*this < o); }
    std::string text() const { return std::to_string(major) + "." + std::to_string(minor); }
};

// The releases the table was measured in, oldest first: Debian 12's,
// Debian 13's and Debian unstable's Mesa (README: the quirk table).
constexpr int kMeasuredReleases = 3;
extern const MesaVersion kMeasuredMesa[kMeasuredReleases];
extern const char *const kMeasuredOn[kMeasuredReleases];  // "Debian 12", ...

// "Mesa 25.0.7" anywhere in a GL_VERSION string; {0, 0} when there is none.
MesaVersion parse_mesa_version(const std::string &gl_version);

// What the reference copies: the departures of one Mesa release (or none,
// `spec`), and that release's llvmpipe where GL leaves a choice.
struct Target {
    bool follow_mesa = true;  // false: --reference spec
    MesaVersion mesa = kMeasuredMesa[kMeasuredReleases - 1];  // a measured release (kMeasuredMesa)
};
// The measured release whose quirks a Mesa of version v gets: v itself when
// measured; else the newest measured (*exact is then false: the host says so).
MesaVersion measured_release_for(MesaVersion v, bool *exact);
// Whether the current context's target llvmpipe (Config::target) is of
// release v or newer (for what llvmpipe itself changed between releases,
// such as wide points).
bool llvmpipe_at_least(MesaVersion v);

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
    MaterialQueryPending,    // glGetMaterialfv answers with a pending glMaterial applied again
};

struct Quirk {
    QuirkId id;
    const char *name;      // as the README, the report and --reference spec name it
    const char *section;   // the GL 2.1 section Mesa departs from
    const char *spec;      // what GL 2.1 says
    const char *mesa;      // what Mesa does instead
    bool present[kMeasuredReleases];  // measured: does this release of Mesa do it? (kMeasuredMesa's order)
    const char *note;      // on which driver, when not all ("" when llvmpipe and softpipe alike)
    // Seen only in what queries read back (tests/conformance/state-queries.c),
    // with no panel in tests/conformance/quirks.c.
    bool queries_only = false;
};

const std::vector<Quirk> &quirk_table();
// "22.3 (Debian 12); not 25.0, 26.2": the measured releases that do it and
// those that do not, for the report and the README's table.
std::string releases_text(const Quirk &q);

// Whether the reference copies this departure: the current context's
// target release has it (never under --reference spec); quirk_in, for a
// target of one's own (a host, a test, with no context).
bool quirk(QuirkId id);
bool quirk_in(const Target &target, QuirkId id);

// The reference calls this where copying the departure made a difference
// (a value GL 2.1 would not have), and the context keeps it
// (Context::quirks_applied). quirk_notes() gives one sentence a quirk
// applied, "note: Mesa 22.3 departs from GL 2.1 §... (quirk NAME) ...",
// which the host shows at exit (the runtime: on stderr, after the
// program's name), --compare users read and the conformance report shows
// beside the run.
void quirk_applied(QuirkId id);
std::vector<std::string> quirk_notes(const struct Context &ctx);

}  // namespace ll::ref
