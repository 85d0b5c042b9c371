// The quirk table (quirks.h). Each entry has a test that shows it on Mesa:
// tests/conformance/quirks.c, one panel a quirk, where --reference spec
// differs from Mesa and the default reference does not; and, for what
// queries read back, tests/conformance/state-queries.c, whose lines are
// marked with the quirk's name.
#include "quirks.h"

#include "context.h"

#include <cstdio>
#include <cstdlib>

namespace ll::ref {

const MesaVersion kMeasuredMesa[kMeasuredReleases] = {{22, 3}, {25, 0}, {26, 2}};
const char *const kMeasuredOn[kMeasuredReleases] = {"Debian 12", "Debian 13", "Debian unstable"};

namespace {
int release_index(MesaVersion v) {
    for (int i = 0; i < kMeasuredReleases; i++)
        if (kMeasuredMesa[i] == v) return i;
    return kMeasuredReleases - 1;
}
}  // namespace

const std::vector<Quirk> &quirk_table() {
    static const std::vector<Quirk> table = {
        {QuirkId::MaterialAtNextDraw, "material-at-next-draw", "2.14.3",
         "glMaterial changes the material at once; glEnable(GL_COLOR_MATERIAL) and glColorMaterial then make "
         "the tracked properties the current colour",
         "a glMaterial outside glBegin/glEnd is kept as a current attribute and applied again at the next "
         "draw, over a glEnable(GL_COLOR_MATERIAL) or glColorMaterial that came in between; glGetMaterialfv "
         "and glGet(GL_CURRENT_COLOR) apply it first, and a glColor read back with GL_CURRENT_COLOR is then "
         "lost to the material",
         {true, false, false}, ""},
        {QuirkId::ScalarCallVectorPname, "scalar-call-vector-pname", "2.14.1, 2.14.2, 3.10",
         "glLightf, glMaterialf, glLightModelf and glFogf take only the scalar parameters (Table 2.10, §3.10); a "
         "vector one, such as GL_POSITION or GL_FOG_COLOR, is GL_INVALID_ENUM and changes nothing",
         "takes the value v as the vector (v, 0, 0, 0): glLightf(GL_LIGHT0, GL_POSITION, 1) makes light 0 "
         "directional from +x, glFogf(GL_FOG_COLOR, 0.5) makes the fog colour (0.5, 0, 0, 0); glLighti, "
         "glLightModeli and glFogi convert a colour as an integer colour; glMaterialf "
         "and glMateriali read three floats past their argument (stack memory; the reference takes 0)",
         {true, true, true}, ""},
        {QuirkId::LineLoopLosesVertex, "line-loop-loses-vertex", "2.6.1",
         "a GL_LINE_LOOP joins each vertex to the next, and the last to the first",
         "two attributes new to the vertex format one after the other inside a GL_LINE_LOOP (glNormal, then "
         "glColor, after a vertex) lose that vertex: the next segment starts at the loop's first vertex, or, "
         "at glEnd, the closing segment is not drawn",
         {true, true, true}, ""},
        {QuirkId::RectAsQuads, "rect-as-quads", "2.10",
         "glRect(x1, y1, x2, y2) is glBegin(GL_POLYGON) with the four corners: under GL_FLAT its colour is "
         "the first corner's, (x1, y1)",
         "draws it as glBegin(GL_QUADS): under GL_FLAT its colour is the last corner's, (x1, y2), and it "
         "joins a GL_QUADS draw before or after it",
         {true, true, true}, ""},
        {QuirkId::SignedArrayNormalization, "signed-array-normalization", "2.8, Table 2.9",
         "a colour or normal array of GL_BYTE, GL_SHORT or GL_INT maps c to (2c + 1) / (2^b - 1)",
         "maps it to max(c / (2^(b-1) - 1), -1), GL 4.2's rule (a GL_BYTE colour of 33 is 66/255, not 67/255), "
         "while glColor3b and glNormal3b keep GL 2.1's",
         {true, true, true}, ""},
        {QuirkId::BitmapCache, "bitmap-cache", "3.7",
         "glBitmap's fragments go through the per-fragment operations at once, with the state at the call",
         "keeps bitmaps of one raster colour and depth that fit a 512x32 window together, and draws them at the "
         "next draw, glClear, glReadPixels or glFlush (or bitmap of another colour, depth or place) with the "
         "state of then: text drawn with blending on and then turned off is drawn opaque, overlapping bits "
         "once",
         {true, true, true}, ""},
        {QuirkId::BitmapFogAtEye, "bitmap-fog-at-eye", "3.10",
         "glBitmap's fragments are fogged with the current raster distance, the raster position's distance "
         "from the eye",
         "fogs them as if they were at the eye (fog coordinate 0): under GL_EXP and GL_EXP2 bitmap text is never "
         "fogged, under GL_LINEAR it takes the factor of distance 0 (the bitmap's quad feeds no fog coordinate to "
         "the fragment program, which reads 0)",
         {true, true, true}, ""},
        {QuirkId::OffsetAnyEnable, "polygon-offset-any-enable", "3.5.5",
         "a filled polygon is offset when GL_POLYGON_OFFSET_FILL is enabled; GL_POLYGON_OFFSET_LINE and "
         "GL_POLYGON_OFFSET_POINT offset only polygons drawn as lines or points",
         "offsets filled polygons when any of the three is enabled (llvmpipe's setup takes the offset without its "
         "enable): a solid drawn while GL_POLYGON_OFFSET_LINE is on for its wireframe moves too",
         {true, true, true}, "llvmpipe only: softpipe follows GL 2.1 here"},
        {QuirkId::OffsetFirstTriangle, "polygon-offset-first-triangle", "3.5.5",
         "each polygon is offset by the enable of the mode it is drawn in (GL_FILL, GL_LINE or GL_POINT, by its "
         "facing)",
         "in a draw with a face not filled, the first triangle's mode decides for every triangle of the draw "
         "(everything drawn at once since the last flush): front faces filled with GL_POLYGON_OFFSET_FILL after a "
         "back face as lines without GL_POLYGON_OFFSET_LINE are not offset, and the other way round the lines are",
         {true, true, true}, ""},
        {QuirkId::MaterialQueryPending, "material-query-pending", "2.14.3, 6.1.3",
         "glGetMaterialfv returns the material as the calls so far made it: a property GL_COLOR_MATERIAL tracks is "
         "the current colour",
         "answers as if a glMaterial made outside glBegin/glEnd since the last draw were applied again over a "
         "glEnable(GL_COLOR_MATERIAL) or glColorMaterial that came in between (a colour made while GL_COLOR_MATERIAL "
         "was on over it), while the draw itself takes the current colour as GL says; Mesa 22.3 did the same at the "
         "draw too (material-at-next-draw)",
         {true, true, true}, "", true},
    };
    return table;
}

std::string releases_text(const Quirk &q) {
    std::string yes, no;
    for (int i = 0; i < kMeasuredReleases; i++) {
        std::string &list = q.present[i] ? yes : no;
        list += (list.empty() ? "" : ", ") + kMeasuredMesa[i].text() + " (" + kMeasuredOn[i] + ")";
    }
    std::string out = yes.empty() ? "none measured" : yes;
    if (!no.empty()) out += "; not " + no;
    if (*q.note) out += "; " + std::string(q.note);
    return out;
}

bool quirk_in(const Target &t, QuirkId id) {
    return t.follow_mesa && quirk_table()[static_cast<size_t>(id)].present[release_index(t.mesa)];
}
namespace {
// The current context's target; a stage run with no context (the unit
// tests) gets Target's default, the newest measured release's.
const Target &current_target() {
    static const Target none;
    const Context *c = current_or_null();
    return c ? c->config.target : none;
}
}  // namespace
bool quirk(QuirkId id) { return quirk_in(current_target(), id); }

MesaVersion parse_mesa_version(const std::string &gl_version) {
    const size_t at = gl_version.find("Mesa ");
    MesaVersion v;
    if (at == std::string::npos ||
        std::sscanf(gl_version.c_str() + at + 5, "%d.%d", &v.major, &v.minor) != 2 || v.major <= 0 || v.minor < 0)
        return {};
    return v;
}

MesaVersion measured_release_for(MesaVersion v, bool *exact) {
    for (const MesaVersion &m : kMeasuredMesa)
        if (m == v) {
            *exact = true;
            return m;
        }
    *exact = false;
    return kMeasuredMesa[kMeasuredReleases - 1];
}

bool llvmpipe_at_least(MesaVersion v) { return current_target().mesa >= v; }

void quirk_applied(QuirkId id) {
    std::vector<bool> &applied = current().quirks_applied;
    if (applied.empty()) applied.resize(quirk_table().size());
    applied[static_cast<size_t>(id)] = true;
}

std::vector<std::string> quirk_notes(const Context &ctx) {
    std::vector<std::string> notes;
    const auto &table = quirk_table();
    for (size_t i = 0; i < ctx.quirks_applied.size(); i++)
        if (ctx.quirks_applied[i])
            notes.push_back("note: Mesa " + ctx.config.target.mesa.text() + " departs from GL 2.1 §" +
                            table[i].section + " here, and the reference copied it (quirk " + table[i].name +
                            "); --reference spec follows GL 2.1");
    return notes;
}

}  // namespace ll::ref
