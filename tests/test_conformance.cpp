// test_conformance <program> <backend> <driver>: the program on Mesa
// (osmesa or egl, GALLIUM_DRIVER=<driver>) against the reference, pixel by
// pixel. The goal is bit-identical images, which llvmpipe (osmesa and egl)
// reaches for every program; where softpipe does not, kExpected below holds
// the tightest bound that holds and the reason for the differing pixels. A failure leaves the Mesa image, the reference
// image and the error image (green equal, yellow 1 LSB, red more) in the
// build tree and prints their paths.
//
// test_conformance gl-errors: the GL errors program prints the same lines on
// every backend, and those lines are tests/conformance/gl-errors.expected.
//
// test_conformance phong <program> <backend> <driver>: the same with
// --shading phong on both sides: Mesa's per-pixel shading (lightlab's GLSL
// program, common/teach/phong_glsl.cpp) against the reference's (light_vertex at
// every fragment, reference/raster.cpp); kPhongExpected holds its bounds.
#include "../common/backends/backend.h"
#include "../common/image/compare.h"
#include "../common/image/image.h"
#include "../reference/quirks.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

namespace {

std::string g_program, g_backend, g_driver;
bool g_phong = false;  // --shading phong on both sides

struct Expected {
    const char *program, *config;  // config: "<backend>-<driver>"
    long long max_pixels;          // pixels allowed to differ at all
    int max_lsb;                   // the largest difference allowed, in 1/255
    const char *reason;
    // The Mesa release the bound was measured on ("25.0"), or "" for one
    // measured on 22.3 that holds on the other releases (ci/matrix runs it
    // on each); a release's own entry comes before the others'.
    const char *mesa = "";
};

// The Mesa this machine has, as the reference looked it up ("25.0.7").
std::string mesa_here() {
    const char *v = std::getenv("LIGHTLAB_MESA_VERSION");
    return v ? v : "";
}
// What the reference copies for this Mesa (the measured release, "25.0").
ll::ref::Target this_target() {
    bool exact = false;
    ll::ref::Target t;
    t.mesa = ll::ref::measured_release_for(ll::ref::parse_mesa_version("Mesa " + mesa_here()), &exact);
    return t;
}
std::string this_release() { return this_target().mesa.text(); }
// Whether version ("25.0.7") is of one of the releases ("25.0", or several
// separated by spaces: "25.0 26.2").
bool same_release(const char *releases, const std::string &version) {
    std::istringstream in(releases);
    for (std::string r; in >> r;)
        if (version.compare(0, r.size(), r) == 0 && (version.size() == r.size() || version[r.size()] == '.'))
            return true;
    return false;
}

// softpipe is a float scanline rasterizer with its own edge rule that steps
// attributes per quad and blends in float; the reference follows
// llvmpipe, so against softpipe a few pixels differ by 1 LSB wherever the
// colour lies near a rounding boundary, and edge pixels may belong to the
// other triangle.
#define SOFTPIPE_EDGES "softpipe: 1 LSB where 255·c is near a half-integer (per-quad stepping, float division by w)"
const Expected kExpected[] = {
    // ---- llvmpipe (osmesa and egl): every program bit-identical but two:
    // a known Mesa bug lightlab-fuzz found and kept as a test (see the
    // program), and one pixel of polyhedra.
#define TWO_SIDED_GAP                                                                                        \
    "known Mesa bug: two-sided lighting, GL_COLOR_MATERIAL on the back face and a glColor inside "         \
    "glBegin/glEnd: Mesa writes saturated green and blue on the back face (14 of lightlab-fuzz's first "  \
    "10000 seeds; see the program's header)"
    {"two-sided-color-material", "osmesa-llvmpipe", 478, 141, TWO_SIDED_GAP},
    {"two-sided-color-material", "egl-llvmpipe", 478, 141, TWO_SIDED_GAP},
    {"two-sided-color-material", "osmesa-softpipe", 478, 231, TWO_SIDED_GAP " (softpipe too, the same 478 pixels)"},
    // ---- Mesa 26.2 (Debian unstable), measured there. Its llvmpipe fuses
    // the fixed-function vertex program's multiply-adds, and the reference
    // follows it (reference/float_ops.h mad_vp): every llvmpipe program is
    // bit-identical there too, but one more pixel of polyhedra. softpipe
    // runs the same program unfused, so where the fused rounding moves a
    // vertex or a colour by an ulp, a few more of its pixels differ.
#define SOFTPIPE_26_2(n)                                                                                     \
    "measured on Mesa 26.2: " n " more than on 22.3, where the reference fuses the vertex program's "           \
    "multiply-adds as 26.2's llvmpipe does and softpipe does not (1 LSB each); otherwise as on 22.3"
    {"attenuation", "egl-softpipe", 1, 1, SOFTPIPE_26_2("1 pixel"), "26.2"},
    {"local-viewer", "egl-softpipe", 5, 1, SOFTPIPE_26_2("1 pixel"), "26.2"},
    {"perspective-clip", "egl-softpipe", 3, 1, SOFTPIPE_26_2("1 pixel"), "26.2"},
    {"spot-cutoffs", "egl-softpipe", 15, 1, SOFTPIPE_26_2("2 pixels"), "26.2"},
    {"polygon-offset", "egl-softpipe", 2323, 216, SOFTPIPE_26_2("4 pixels"), "26.2"},
    {"teapots", "egl-softpipe", 421, 191, SOFTPIPE_26_2("2 pixels"), "26.2"},
    {"tea-set", "egl-softpipe", 334, 199, SOFTPIPE_26_2("2 pixels"), "26.2"},
    {"quirks", "egl-softpipe", 17437, 255,
     "softpipe through egl on Mesa 26.2, measured: panel 8's unoffset square and its lines as on 22.3, and 2 "
     "pixels more where the reference fuses the vertex program's multiply-adds (see SOFTPIPE_26_2)", "26.2"},
#define POLYHEDRA_GAP                                                                                          \
    "one pixel of the lit icosahedron (532,89), where the reference's green is 169.500015/255 and rounds up: "  \
    "llvmpipe's is a hair under the half and rounds down, the kind of 1-ulp lighting difference random "        \
    "programs still find (lightlab-fuzz); not yet traced to its stage"
    {"polyhedra", "osmesa-llvmpipe", 1, 1, POLYHEDRA_GAP},
    {"polyhedra", "egl-llvmpipe", 1, 1, POLYHEDRA_GAP},
    {"polyhedra", "egl-llvmpipe", 2, 1,
     "measured on Mesa 26.2: (532,89) as on 22.3, and one more pixel of the lit icosahedron, (398,196), 1 LSB "
     "the other way (the reference's green 168, llvmpipe's 169): a colour near a half-integer again; not yet "
     "traced to its stage", "26.2"},
    // ---- softpipe
    {"light-position", "osmesa-softpipe", 8, 1, SOFTPIPE_EDGES},
    {"light-colors", "osmesa-softpipe", 5, 1, SOFTPIPE_EDGES},
    {"spotlight", "osmesa-softpipe", 5, 1, SOFTPIPE_EDGES},
    {"global-ambient", "osmesa-softpipe", 4, 1, SOFTPIPE_EDGES},
    {"emission", "osmesa-softpipe", 5, 1, SOFTPIPE_EDGES},
    {"materials", "osmesa-softpipe", 1, 1, SOFTPIPE_EDGES},
    {"spot-floor", "osmesa-softpipe", 321, 214,
     "the floor's far edge, one row of pixels against the white background (up to 214 LSB), which "
     "softpipe's edge rule gives to the other side; a few pixels inside by 1 LSB (measured: 321)"},
    {"transparency", "osmesa-softpipe", 43206, 1,
     "softpipe blends in float and rounds once; llvmpipe (and the reference) round each 8-bit product: "
     "1 LSB on 5.3% of the pixels, all inside the blended spheres"},
    {"flat-smooth", "osmesa-softpipe", 13, 20,
     "13 edge pixels: softpipe's edge rule gives them to the neighbouring flat triangle, whose colour "
     "differs by up to 20 LSB"},
    {"perspective-clip", "osmesa-softpipe", 2, 1, SOFTPIPE_EDGES},
    {"colored-lights", "osmesa-softpipe", 1, 1, SOFTPIPE_EDGES},
    {"local-viewer", "osmesa-softpipe", 4, 1, SOFTPIPE_EDGES},
    {"normalize-scale", "osmesa-softpipe", 2, 1, SOFTPIPE_EDGES},
    {"lines-points", "osmesa-softpipe", 4429, 255,
     "softpipe's lines and points cover other pixels than llvmpipe's and the reference's (line against "
     "background: 255 LSB)"},
    {"lines-points", "osmesa-softpipe", 4433, 255,
     "measured on Mesa 25.0 and 26.2: 4 pixels more than on 22.3, where the reference's lines follow llvmpipe 22.3's "
     "rounding; softpipe's lines and points cover other pixels than llvmpipe's (line against background: 255 LSB)",
     "25.0 26.2"},
    {"alpha-blend", "osmesa-softpipe", 114989, 98,
     "softpipe splits each GL_QUADS quad along the other diagonal (draw's (v0,v1,v3), (v1,v2,v3); llvmpipe "
     "gets (v0,v1,v2), (v0,v2,v3)), so the interpolated colours inside differ, and it blends in float"},
    {"spot-cutoffs", "osmesa-softpipe", 13, 1, SOFTPIPE_EDGES},
    {"quad-split", "osmesa-softpipe", 14500, 255,
     "softpipe splits every quad as llvmpipe's clipping pipeline does, (v0,v1,v3), (v1,v2,v3), and draws a "
     "quad strip's two triangles in that order too: the quads llvmpipe splits the other way differ inside, "
     "and a dart's covered area differs (background against white: 255 LSB)"},
    {"unlit-constant", "osmesa-softpipe", 1217, 255,
     "the constant colours are identical; the two triangles with a colour per vertex differ by 1 LSB where "
     "softpipe's per-quad interpolation of 0.5 rounds the other way, and its line covers other pixels "
     "(see lines-points: 255 LSB against the background)"},
    {"display-lists", "osmesa-softpipe", 803, 255,
     "the lines and points of the mode panels cover other pixels on softpipe (see lines-points: 255 LSB "
     "against the background), and its quads split the other way inside"},
    {"list-quadrics", "osmesa-softpipe", 9, 225,
     "9 edge pixels that softpipe's edge rule gives to the neighbouring quadric or the floor (a different "
     "surface: up to 225 LSB)"},
    {"teapots", "osmesa-softpipe", 419, 191,
     "the wire teapot's lines cover other pixels on softpipe (see lines-points), and edge pixels of the "
     "solid teapots' small triangles go to the neighbouring triangle"},
    {"fog", "osmesa-softpipe", 1432, 137,
     "the fogged lines and points cover other pixels on softpipe (see lines-points: 439 pixels over 1 LSB), "
     "and in 993 pixels of the exp2 panel softpipe's fog factor (its own exp2) rounds the other way by 1"},
    {"tea-set", "osmesa-softpipe", 332, 199,
     "the wire cup's and spoon's lines cover other pixels on softpipe (see lines-points), and edge pixels of "
     "the solid set's small triangles go to the neighbouring triangle (see teapots)"},
    {"polyhedra", "osmesa-softpipe", 2002, 204,
     "the wire solids' lines cover other pixels on softpipe (see lines-points), and its edge rule gives rim "
     "pixels of the small faces to the neighbouring face or the background"},
    {"facets", "osmesa-softpipe", 2, 102,
     "2 edge pixels that softpipe's edge rule gives to the neighbouring flat face (a different constant "
     "colour: 102 LSB)"},
    {"combined-terms", "osmesa-softpipe", 5043, 179,
     "the wire sphere's lines cover other pixels on softpipe (see lines-points; line against background), "
     "and a few edge pixels of the lit spheres go to the neighbouring triangle"},
    {"mesh-shading", "osmesa-softpipe", 3924, 204,
     "the wire sphere's lines cover other pixels on softpipe (see lines-points; line against background), "
     "and a few edge pixels of the flat sphere go to the neighbouring triangle"},
    {"scissor-alpha", "osmesa-softpipe", 14, 204,
     "14 rim pixels of the scissored sphere that softpipe's edge rule gives to the background (up to 204 LSB); "
     "the scissor and alpha tests themselves agree"},
    {"push-attrib", "osmesa-softpipe", 6227, 204,
     "the blended rectangle (softpipe blends in float: 1 LSB), the outlined square's lines (see lines-points) "
     "and sphere rim pixels by softpipe's edge rule; the attribute stacks themselves agree"},
    {"clip-plane", "osmesa-softpipe", 196, 210,
     "the wire cube's lines cover other pixels on softpipe (see lines-points), and its edge rule moves rim "
     "pixels of the cut surfaces; where the planes cut is the same"},
    {"polygon-modes", "osmesa-softpipe", 1582, 229,
     "softpipe's lines and points cover other pixels than llvmpipe's (see lines-points: against the background)"},
    {"text-lab", "osmesa-softpipe", 4, 143,
     "4 rim pixels of the sphere that softpipe's edge rule gives to the background; the text is identical"},
    {"stroke-text", "osmesa-softpipe", 330, 229,
     "the stroke letters are lines, and softpipe's lines cover other pixels (see lines-points)"},
    {"stencil", "osmesa-softpipe", 721, 1,
     "the blended floor: softpipe blends in float and rounds once (see transparency); the stencil values agree"},
    {"wide-points", "osmesa-softpipe", 1298, 229,
     "softpipe's points cover other pixels than llvmpipe's (see lines-points: against the background)"},
    {"wide-lines", "osmesa-softpipe", 5421, 255,
     "softpipe draws wide lines its own way (other pixels at the sides and ends: line against background)"},
    {"polygon-offset-modes", "osmesa-softpipe", 1838, 232,
     "the wires and the torus's back faces are lines, and softpipe's cover other pixels (see lines-points); "
     "the points are softpipe's squares"},
    {"polygon-offset-depths", "osmesa-softpipe", 16, 230,
     "the last case's lines of a triangle of no area: softpipe covers other pixels with them (see lines-points)"},
    {"polygon-offset", "osmesa-softpipe", 2319, 216,
     "the wire outlines are lines, and softpipe's cover other pixels (see lines-points); the offset solids agree "
     "but for rim pixels of its edge rule"},
    {"robot-arm", "osmesa-softpipe", 3, 57,
     "3 edge pixels that softpipe's edge rule gives to the neighbouring face of a cube (up to 57 LSB)"},
    {"quirks", "osmesa-softpipe", 17435, 255,
     "softpipe blends in float (the blended triangle: 1 LSB), its edge rule moves a few sphere rim pixels, "
     "and its lines cover other pixels (the inner loop's vertical sides against the background: 255 LSB); and "
     "softpipe does not offset panel 8's filled square under GL_POLYGON_OFFSET_LINE (10000 pixels): it follows "
     "GL 2.1 where llvmpipe's setup does not (quirk polygon-offset-any-enable)"},
    {"color-material", "osmesa-softpipe", 25600, 253,
     "softpipe splits the colour-array quad along the other diagonal (see alpha-blend): its interior differs"},
    {"separate-specular", "osmesa-softpipe", 4, 1, SOFTPIPE_EDGES},
    {"normal-after-arrays", "osmesa-softpipe", 120, 193,
     "the line: softpipe's lines cover other pixels than llvmpipe's and the reference's (see lines-points)"},
    {"material-order", "osmesa-softpipe", 16, 204,
     "16 pixels on the spheres' rims: softpipe's edge rule gives 3 of them to the background (up to 204 LSB), "
     "the rest differ by 1 LSB as elsewhere"},
    {"material-order", "osmesa-softpipe", 22, 204,
     "measured on Mesa 25.0 and 26.2, which draw GL's material (no material-at-next-draw): 22 pixels on the spheres' "
     "rims, where softpipe's edge rule gives some to the background (up to 204 LSB), the rest 1 LSB", "25.0 26.2"},
    {"vertex-forms", "osmesa-softpipe", 128, 255,
     "softpipe's edge rule gives pixels on the 45-degree edges (the two right triangles' and the diamond's) to "
     "the other side (background against colour, 255 LSB); everything else, the rectangles too, is identical"},
    {"quadrics", "osmesa-softpipe", 917, 208,
     "the wire sphere: softpipe's lines cover other pixels than llvmpipe's and the reference's (see "
     "lines-points: line against background, up to 208 LSB), and 2 rim pixels of the cylinder by its edge rule; "
     "the filled quadrics are identical"},
    {"phong-lists", "osmesa-softpipe", 860, 204,
     "the wire spheres are lines, and softpipe's cover other pixels (see lines-points: line against background "
     "or sphere); its edge rule moves a few rim pixels of the solid spheres"},
    {"state-queries", "osmesa-softpipe", 4, 237,
     "4 pixels on the spheres' rims: softpipe's edge rule gives 2 of them to the background (up to 237 LSB), "
     "the rest differ by 1 LSB as elsewhere"},
};

// --shading phong. Measured (Mesa 22.3, LLVM 15): on llvmpipe, osmesa and egl
// alike, every program bit-identical but four. The shader does the
// reference's operations in the reference's order, and the reference copies
// llvmpipe's arithmetic: the same pow (exp2(log2(x)·y), gallivm's
// polynomials), RSQ (1/sqrt), DP3 order, and llvmpipe interpolates the
// shader's varyings with the float plane equations, perspective-correct
// through 1/w, that the reference's PhongPlanes build for the same values
// (eye position, normal, colour). The four:
#define PHONG_HALF_ULP                                                                                          \
    "3 pixels of lit faces whose 255·c lies within an ulp of a half-integer: the reference's sum is a hair "  \
    "over (polyhedra (335,90): green 143.500015) and the shader's a hair under, 1 LSB; not traced to one "   \
    "operation (the fixed-function path has one such pixel in polyhedra)"
#define PHONG_OBJECT_SPACE                                                                                      \
    "4 highlight pixels, 1 LSB: the reference lights these spheres in object coordinates, as Mesa's fixed "   \
    "function does for a distant light under a rotating modelview (transform.cpp), and the shader lights in " \
    "eye coordinates: the same equation, rounded in other coordinates"
#define PHONG_MATERIAL_IN_BEGIN                                                                                 \
    "the lit triangle of list 21 sets glMaterial between its vertices: GLSL has no per-vertex material, so "   \
    "the shader lights it with the material Mesa holds at the draw (gl_FrontMaterial) and the reference with " \
    "the one it holds when it rasterizes (the last glMaterial): the whole triangle, up to 178 LSB (the "      \
    "program warns)"
#define PHONG_HALF_FILLED                                                                                        \
    "draws with one face filled and the other as lines or points (glPolygonMode): both shade the filled faces " \
    "per pixel, but the shader lights the other face's lines per fragment too, where the reference lights " \
    "them per vertex (the program warns): 66 line pixels, up to 7 LSB"
// softpipe: its rasterizer's differences from llvmpipe, as without Phong
// (its edge rule, per-quad interpolation, float blending: the reasons of
// kExpected), and 1 LSB where 255·c is near a half-integer, now at more
// pixels of some programs, since its exp2 and log2 are not gallivm's.
#define SOFTPIPE_PHONG "softpipe: 1 LSB where 255·c is near a half-integer (per-quad interpolation, its own exp2 and log2)"
const Expected kPhongExpected[] = {
    {"polyhedra", "osmesa-llvmpipe", 3, 1, PHONG_HALF_ULP},
    {"polyhedra", "egl-llvmpipe", 3, 1, PHONG_HALF_ULP},
    {"clip-plane", "osmesa-llvmpipe", 3, 1, PHONG_HALF_ULP},
    {"clip-plane", "egl-llvmpipe", 3, 1, PHONG_HALF_ULP},
    {"combined-terms", "osmesa-llvmpipe", 4, 1, PHONG_OBJECT_SPACE},
    {"combined-terms", "egl-llvmpipe", 4, 1, PHONG_OBJECT_SPACE},
    {"display-lists", "osmesa-llvmpipe", 1452, 178, PHONG_MATERIAL_IN_BEGIN},
    {"display-lists", "egl-llvmpipe", 1452, 178, PHONG_MATERIAL_IN_BEGIN},
    {"polygon-offset-modes", "osmesa-llvmpipe", 66, 7, PHONG_HALF_FILLED},
    {"polygon-offset-modes", "egl-llvmpipe", 66, 7, PHONG_HALF_FILLED},
    // ---- softpipe (the demos and the programs that exercise the shader's
    // terms; tests/CMakeLists.txt)
    {"light-position", "osmesa-softpipe", 2, 1, SOFTPIPE_PHONG},
    {"light-colors", "osmesa-softpipe", 5, 1, SOFTPIPE_PHONG},
    {"attenuation", "osmesa-softpipe", 1, 1, SOFTPIPE_PHONG},
    {"spotlight", "osmesa-softpipe", 6, 1, SOFTPIPE_PHONG},
    {"global-ambient", "osmesa-softpipe", 5, 1, SOFTPIPE_PHONG},
    {"emission", "osmesa-softpipe", 2, 1, SOFTPIPE_PHONG},
    {"materials", "osmesa-softpipe", 6, 1, SOFTPIPE_PHONG},
    {"transparency", "osmesa-softpipe", 41901, 1,
     "softpipe blends in float and rounds once; llvmpipe (and the reference) round each 8-bit product: "
     "1 LSB on 5.2% of the pixels, all inside the blended spheres (as without Phong)"},
    {"flat-smooth", "osmesa-softpipe", 13, 20,
     "13 edge pixels of the GL_FLAT half: softpipe's edge rule gives them to the neighbouring flat triangle "
     "(as without Phong: GL_FLAT is not Phong-shaded)"},
    {"spot-floor", "osmesa-softpipe", 320, 214,
     "the floor's far edge, one row of pixels against the white background, which softpipe's edge rule gives "
     "to the other side (as without Phong)"},
    {"local-viewer", "osmesa-softpipe", 9, 1, SOFTPIPE_PHONG},
    {"normalize-scale", "osmesa-softpipe", 1, 1, SOFTPIPE_PHONG},
    {"spot-cutoffs", "osmesa-softpipe", 6, 1, SOFTPIPE_PHONG},
    {"colored-lights", "osmesa-softpipe", 3, 1, SOFTPIPE_PHONG},
    {"color-material", "osmesa-softpipe", 25599, 255,
     "softpipe splits the colour-array quad along the other diagonal (see alpha-blend): the colours "
     "interpolated inside, and so the tracked material, differ (as without Phong)"},
    {"fog", "osmesa-softpipe", 1432, 137,
     "the fogged lines and points cover other pixels on softpipe (see lines-points), and its fog factor (its "
     "own exp2) rounds the other way by 1 in the exp2 panel (as without Phong)"},
    {"clip-plane", "osmesa-softpipe", 195, 210,
     "the wire cube's lines cover other pixels on softpipe (see lines-points), and its edge rule moves rim "
     "pixels of the cut surfaces (as without Phong)"},
    {"list-quadrics", "osmesa-softpipe", 10, 225,
     "10 edge pixels that softpipe's edge rule gives to the neighbouring quadric or the floor (as without Phong)"},
    {"facets", "osmesa-softpipe", 2, 102,
     "2 edge pixels that softpipe's edge rule gives to the neighbouring flat face (as without Phong: GL_FLAT "
     "is not Phong-shaded)"},
    {"combined-terms", "osmesa-softpipe", 5038, 179,
     "the wire sphere's lines cover other pixels on softpipe (see lines-points), and edge pixels of the lit "
     "spheres go to the neighbouring triangle (as without Phong: 5043 pixels)"},
    {"mesh-shading", "osmesa-softpipe", 3920, 204,
     "the wire sphere's lines cover other pixels on softpipe (see lines-points), and edge pixels of the flat "
     "and the smooth sphere go to the neighbouring triangle (as without Phong: 3924 pixels)"},
    {"phong-lists", "osmesa-softpipe", 864, 204,
     "the wire spheres' lines cover other pixels on softpipe (see lines-points), its edge rule moves rim pixels "
     "of the solid ones, and 1 LSB near half-integers (as without Phong: 860 pixels)"},
    {"teapots", "osmesa-softpipe", 416, 191,
     "the wire teapot's lines cover other pixels on softpipe (see lines-points), and edge pixels of the solid "
     "teapots' small triangles go to the neighbouring triangle (as without Phong)"},
};

// The bound for program on config with this machine's Mesa: its release's
// own entry, else the entry for every release. softpipe through egl (where
// Mesa has no OSMesa) is softpipe through osmesa: the same rasterizer
// drawing a window-system buffer, measured the same on Mesa 22.3, where the
// two can be compared.
const Expected *expected_for(const std::string &program, const std::string &config) {
    const std::string mesa = mesa_here();
    for (const std::string &c : {config, config == "egl-softpipe" ? std::string("osmesa-softpipe") : config}) {
        const Expected *any = nullptr;
        const Expected *first = g_phong ? std::begin(kPhongExpected) : std::begin(kExpected);
        const Expected *last = g_phong ? std::end(kPhongExpected) : std::end(kExpected);
        for (const Expected *e = first; e != last; e++) {
            if (program != e->program || c != e->config) continue;
            if (*e->mesa == 0 && !any) any = e;
            if (*e->mesa && same_release(e->mesa, mesa)) return e;
        }
        if (any) return any;
    }
    return nullptr;
}

// The quirks the reference noted it copied (reference/quirks.h: one stderr
// line each, "... here, and the reference copied it (quirk NAME) ..."), as
// "NAME §SECTION" for the report; empty when it copied none.
std::string quirks_noted(const std::string &err) {
    std::string out;
    for (const std::string &line : lltest::lines(err)) {
        const size_t at = line.find("(quirk ");
        if (at == std::string::npos) continue;
        const std::string name = line.substr(at + 7, line.find(')', at) - at - 7);
        for (const auto &q : ll::ref::quirk_table())
            if (name == q.name) out += (out.empty() ? "" : "; ") + name + " §" + q.section;
    }
    return out;
}

// One line of DIR/quirks.tsv for ci/report's "Where Mesa departs from GL 2.1":
// backend, program, quirk name, GL 2.1 section, what GL says, what Mesa does,
// Mesa versions, the evidence in words, Mesa's image and --reference spec's
// ("-" when the evidence is printed lines).
void write_quirk_evidence(FILE *f, const std::string &backend, const std::string &program, const ll::ref::Quirk &q,
                          const std::string &evidence, const std::string &mesa_png, const std::string &spec_png) {
    if (!f) return;
    std::fprintf(f, "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", backend.c_str(), program.c_str(), q.name, q.section,
                 q.spec, q.mesa, ll::ref::releases_text(q).c_str(), evidence.c_str(), mesa_png.c_str(), spec_png.c_str());
}

// Lines of a state-printing program that one Mesa release prints otherwise
// and the reference cannot follow, each measured, with the reason.
struct KnownLineGap {
    const char *program, *mesa;
    size_t first, last;  // the lines, from 1
    const char *reason;
};
const KnownLineGap kKnownLineGaps[] = {
    {"state-queries", "25.0 26.2", 3, 4,
     "case 3: after glGet(GL_CURRENT_COLOR) Mesa 25.0 (and 26.2) answers glGetMaterialfv with the glMaterial's blue, before and "
     "after a draw that it draws in the current colour's orange: it keeps the material it answers with apart from "
     "the one it draws, where the reference, with one material, answers orange as it draws"},
};
const KnownLineGap *known_line_gap(const std::string &program, size_t line) {
    for (const KnownLineGap &g : kKnownLineGaps)
        if (program == g.program && same_release(g.mesa, mesa_here()) && line >= g.first && line <= g.last) return &g;
    return nullptr;
}

std::string render(const std::string &dir, const std::string &backend, const std::string &driver,
                   std::string *quirks = nullptr) {
    const std::string out = dir + "/" + g_program + "." + backend + (driver.empty() ? "" : "-" + driver) + ".png";
    std::map<std::string, std::string> env;
    if (!driver.empty()) env["GALLIUM_DRIVER"] = driver;
    std::vector<std::string> argv = {lltest::bin(g_program), "--backend", backend, "--output", out};
    if (g_phong) argv.insert(argv.end(), {"--shading", "phong"});
    auto r = lltest::run(argv, ".", env);
    EXPECT_EQ(r.exit_code, 0) << g_program << " --backend " << backend << " failed:\n" << r.err;
    if (quirks) *quirks = quirks_noted(r.err);
    return out;
}

TEST(Conformance, MatchesTheReference) {
    const std::string config = g_backend + "-" + g_driver;
    const std::string shading = g_phong ? " --shading phong" : "";
    const std::string dir = lltest::fresh_dir("conformance/" + g_program + "." + config + (g_phong ? ".phong" : ""));
    const std::string mesa = render(dir, g_backend, g_driver);
    std::string quirks;
    const std::string ref = render(dir, "reference", "", &quirks);
    auto a = lltest::load(mesa), b = lltest::load(ref);
    ll::CompareReport r;
    try {
        r = ll::compare_images(a, b, mesa, ref);
    } catch (const std::exception &e) {
        FAIL() << e.what();
    }
    const Expected *e = expected_for(g_program, config);
    const long long allowed = e ? e->max_pixels : 0;
    const int allowed_lsb = e ? e->max_lsb : 0;
    const long long differing = r.pixels - r.identical;
    std::printf("%s%s on %s vs reference:\n%s", g_program.c_str(), shading.c_str(), config.c_str(),
                ll::format_report(r).c_str());
    std::printf("allowed on Mesa %s: %lld pixels, %d LSB: %s%s%s\n", mesa_here().c_str(), allowed, allowed_lsb,
                e ? e->reason : "bit-identical", e ? " (the bound measured on Mesa " : "",
                e ? (std::string(*e->mesa ? e->mesa : "22.3, and every release it holds on") + ")").c_str() : "");
    const bool pass = differing <= allowed && r.max_error_lsb <= allowed_lsb;
    const std::string diff = dir + "/" + g_program + ".error.png";
    if (differing > 0) ll::write_image(ll::error_image(a, b), diff);
    // One line for ci/report (build/report/index.html), tab-separated:
    // program, config, status, pixels, identical, largest error, x, y,
    // allowed pixels, allowed LSB, reason, Mesa image, reference image,
    // error image ("-" when identical), the --explain command for the worst
    // pixel, the quirks the reference copied ("NAME §SECTION; ...", or "-").
    if (FILE *f = std::fopen((dir + "/result.tsv").c_str(), "w")) {
        std::fprintf(f, "%s\t%s\t%s\t%lld\t%lld\t%d\t%d\t%d\t%lld\t%d\t%s\t%s\t%s\t%s\t%s\t%s\n", g_program.c_str(),
                     (config + (g_phong ? "-phong" : "")).c_str(), pass ? "pass" : "FAIL", r.pixels, r.identical, r.max_error_lsb, r.max_x, r.max_y,
                     allowed, allowed_lsb, e ? e->reason : "bit-identical", mesa.c_str(), ref.c_str(),
                     differing > 0 ? diff.c_str() : "-",
                     (lltest::bin(g_program) + " --backend reference" + shading + " --explain " +
                      std::to_string(r.max_x) + "," + std::to_string(r.max_y))
                         .c_str(),
                     quirks.empty() ? "-" : quirks.c_str());
        std::fclose(f);
    }
    if (!pass) {
        ADD_FAILURE() << g_program << shading << " on " << config << ": " << differing << " pixels differ (allowed "
                      << allowed << "), largest error " << r.max_error_lsb << " LSB (allowed " << allowed_lsb
                      << ") at (" << r.max_x << "," << r.max_y << ")\n  Mesa image:      " << mesa
                      << "\n  reference image: " << ref << "\n  error image:     " << diff
                      << "\n  explain a pixel: " << lltest::bin(g_program) << " --backend reference" << shading
                      << " --explain " << r.max_x << "," << r.max_y;
    }
}

}  // namespace

int main(int argc, char **argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // The quirks of the Mesa on this machine (LIGHTLAB_MESA_VERSION for the
    // programs started here, and this_target() for this test's own
    // expectations).
    ll::resolve_reference_target("mesa", true);
    if (argc == 2 && std::string(argv[1]) == "gl-errors") {
        // The errors program: the same lines from every backend, and GL's;
        // and lightlab's report of each error as it happens, on stderr, the
        // same lines on every backend (gl-errors.reports).
        std::ifstream in(LIGHTLAB_SOURCE_DIR "/tests/conformance/gl-errors.expected");
        std::stringstream expected;
        expected << in.rdbuf();
        std::ifstream rin(LIGHTLAB_SOURCE_DIR "/tests/conformance/gl-errors.reports");
        std::stringstream expected_reports;
        expected_reports << rin.rdbuf();
        int failures = 0;
        const std::string dir = lltest::fresh_dir("conformance/gl-errors");
        const std::vector<std::string> backends = lltest::backends({"reference"});
        for (const std::string &name : backends) {
            const char *backend = name.c_str();
            auto r = lltest::run({lltest::bin("gl-errors"), "--backend", backend, "--output", dir + "/gl-errors.png"});
            if (r.exit_code != 0 || r.signal != 0) {
                std::printf("FAIL: gl-errors --backend %s exited %d (signal %d): %s\n", backend, r.exit_code, r.signal,
                            r.err.c_str());
                failures++;
            } else if (r.out != expected.str()) {
                std::printf("FAIL: gl-errors --backend %s printed, where gl-errors.expected has:\n%s\n---\n%s\n", backend,
                            r.out.c_str(), expected.str().c_str());
                failures++;
            } else if (std::string reports; [&] {
                           for (const std::string &l : lltest::lines(r.err))
                               if (l.find(" from gl") != std::string::npos) reports += l + "\n";
                           return reports != expected_reports.str();
                       }()) {
                std::printf("FAIL: gl-errors --backend %s reported on stderr, where gl-errors.reports has:\n%s\n---\n%s\n",
                            backend, r.err.c_str(), expected_reports.str().c_str());
                failures++;
            } else {
                std::printf("ok: gl-errors --backend %s: %zu lines as expected\n", backend, lltest::lines(r.out).size());
            }
        }
        std::printf("%d passed, %d failed\n", static_cast<int>(backends.size()) - failures, failures);
        return failures ? 1 : 0;
    }
    if (argc == 4 && std::string(argv[1]) == "same-output") {
        // An absurd-input program (tests/absurd/): each line is one case's
        // pixel summary (count, box, centre, hash, glGetError); Mesa's lines
        // and the reference's must be the same, line for line.
        const std::string program = argv[2], backend = argv[3];
        const std::string dir = lltest::fresh_dir("conformance/" + program + "." + backend);
        auto mesa = lltest::run({lltest::bin(program), "--backend", backend, "--output", dir + "/mesa.png"});
        auto ref = lltest::run({lltest::bin(program), "--backend", "reference", "--output", dir + "/reference.png"});
        if (mesa.exit_code != 0 || mesa.signal || ref.exit_code != 0 || ref.signal) {
            std::printf("FAIL: %s exited %d (signal %d) on %s, %d (signal %d) on the reference:\n%s%s\n", program.c_str(),
                        mesa.exit_code, mesa.signal, backend.c_str(), ref.exit_code, ref.signal, mesa.err.c_str(),
                        ref.err.c_str());
            std::printf("0 passed, 1 failed\n");
            return 1;
        }
        const auto a = lltest::lines(mesa.out), b = lltest::lines(ref.out);
        int passed = 0, failed = 0;
        for (size_t i = 0; i < std::max(a.size(), b.size()); i++) {
            const std::string la = i < a.size() ? a[i] : "(no line)", lb = i < b.size() ? b[i] : "(no line)";
            if (la == lb) {
                passed++;
            } else {
                failed++;
                std::printf("FAIL: case %zu differs\n  %-9s %s\n  %-9s %s\n", i + 1, backend.c_str(), la.c_str(),
                            "reference", lb.c_str());
            }
        }
        std::printf("%s on %s vs the reference: %zu cases\n%d passed, %d failed\n", program.c_str(), backend.c_str(),
                    a.size(), passed, failed);
        return failed ? 1 : 0;
    }
    if (argc == 2 && std::string(argv[1]) == "readme-quirks") {
        // The README's quirk table has one row per quirk of the table in
        // reference/quirks.cpp, "| `NAME` | §SECTION |", and no other.
        std::ifstream in(LIGHTLAB_SOURCE_DIR "/README.md");
        std::vector<std::string> rows;
        for (std::string line; std::getline(in, line);)
            if (line.compare(0, 3, "| `") == 0 && line.find("` | §") != std::string::npos) rows.push_back(line);
        int failures = 0;
        // Each row ends with one column per measured release, "yes" or
        // "no" as the table's `present` says.
        for (const auto &q : ll::ref::quirk_table()) {
            const std::string head = std::string("| `") + q.name + "` | §" + q.section + " |";
            std::string tail;
            for (int i = 0; i < ll::ref::kMeasuredReleases; i++) tail += q.present[i] ? " yes |" : " no |";
            const auto row = std::find_if(rows.begin(), rows.end(),
                                          [&](const std::string &r) { return r.compare(0, head.size(), head) == 0; });
            const bool found = row != rows.end();
            const bool releases = found && row->size() >= tail.size() &&
                                  row->compare(row->size() - tail.size(), tail.size(), tail) == 0;
            std::printf("%s: %s\n", found && releases ? "ok" : "FAIL",
                        (head + (!found     ? ": no such row in README.md"
                                 : releases ? tail
                                            : ": its release columns are not" + tail + " (reference/quirks.cpp)"))
                            .c_str());
            failures += !(found && releases);
        }
        if (rows.size() != ll::ref::quirk_table().size()) {
            std::printf("FAIL: README.md has %zu quirk rows, the table %zu\n", rows.size(), ll::ref::quirk_table().size());
            failures++;
        }
        std::printf("%d failed\n", failures);
        return failures ? 1 : 0;
    }
    if (argc == 4 && std::string(argv[1]) == "quirk-output") {
        // A program that prints state (tests/conformance/state-queries.c):
        // the reference prints Mesa's lines, each one; with --reference spec
        // it differs from Mesa exactly on the lines marked "[quirk NAME]",
        // where Mesa departs from GL 2.1, and NAME is in the quirk table.
        const std::string program = argv[2], backend = argv[3];
        const std::string dir = lltest::fresh_dir("conformance/" + program + "-output." + backend);
        auto mesa = lltest::run({lltest::bin(program), "--backend", backend, "--output", dir + "/mesa.png"});
        auto ref = lltest::run({lltest::bin(program), "--backend", "reference", "--output", dir + "/reference.png"});
        auto spec = lltest::run(
            {lltest::bin(program), "--backend", "reference", "--reference", "spec", "--output", dir + "/spec.png"});
        for (const auto *r : {&mesa, &ref, &spec})
            if (r->exit_code || r->signal) {
                std::printf("FAIL: %s exited %d (signal %d): %s\n0 passed, 1 failed\n", program.c_str(), r->exit_code,
                            r->signal, r->err.c_str());
                return 1;
            }
        const auto a = lltest::lines(mesa.out), b = lltest::lines(ref.out), c = lltest::lines(spec.out);
        int passed = 0, failed = 0;
        std::map<std::string, int> marked, differing;  // by quirk name
        if (a.size() != b.size() || a.size() != c.size()) {
            std::printf("FAIL: %zu lines on %s, %zu on the reference, %zu on --reference spec\n", a.size(),
                        backend.c_str(), b.size(), c.size());
            failed++;
        }
        for (size_t i = 0; i < std::min({a.size(), b.size(), c.size()}); i++) {
            const size_t mark = a[i].find(" [quirk ");
            std::string name;
            if (mark != std::string::npos) name = a[i].substr(mark + 8, a[i].size() - mark - 9);
            bool known = false, here = false;  // here: this release of Mesa has the quirk
            for (const auto &q : ll::ref::quirk_table())
                if (name == q.name) known = true, here = ll::ref::quirk_in(this_target(), q.id);
            const bool same_as_mesa = b[i] == a[i], spec_differs = c[i] != a[i];
            if (!name.empty()) {
                marked[name]++;
                differing[name] += spec_differs;
            }
            const bool ok = same_as_mesa && (name.empty() ? !spec_differs : known && spec_differs == here);
            const KnownLineGap *gap = ok ? nullptr : known_line_gap(program, i + 1);
            if (gap) {
                std::printf("known gap: line %zu, Mesa %s (%s)\n  %-16s %s\n  %-16s %s\n", i + 1, gap->mesa,
                            gap->reason, backend.c_str(), a[i].c_str(), "reference", b[i].c_str());
                passed++;
                continue;
            }
            (ok ? passed : failed)++;
            if (!ok)
                std::printf("FAIL: line %zu%s\n  %-16s %s\n  %-16s %s\n  %-16s %s\n", i + 1,
                            name.empty() ? " (no quirk: all three must agree)"
                            : !known     ? " (marked with a quirk the table does not have)"
                            : here       ? " (a quirk: the reference as Mesa, --reference spec not)"
                                         : " (a quirk this Mesa release does not have: all three must agree)",
                            backend.c_str(), a[i].c_str(), "reference", b[i].c_str(), "reference spec", c[i].c_str());
        }
        if (FILE *f = std::fopen((dir + "/quirks.tsv").c_str(), "w")) {
            for (const auto &q : ll::ref::quirk_table())
                if (marked.count(q.name))
                    write_quirk_evidence(f, backend, program, q,
                                         std::to_string(differing[q.name]) + " of the " + std::to_string(marked[q.name]) +
                                             " lines marked with it differ between " + backend +
                                             " and --reference spec (the reference prints " + backend + "'s)",
                                         "-", "-");
            std::fclose(f);
        }
        std::printf("%s on %s, the reference and --reference spec: %zu lines\n%d passed, %d failed\n",
                    program.c_str(), backend.c_str(), a.size(), passed, failed);
        return failed ? 1 : 0;
    }
    if (argc == 3 && std::string(argv[1]) == "quirks-spec") {
        // The quirks program (tests/conformance/quirks.c): with --reference
        // spec the reference must differ from Mesa in each quirk's panel
        // (the first two, in the table's order) and nowhere else.
        const std::string backend = argv[2], dir = lltest::fresh_dir("conformance/quirks-spec." + backend);
        const std::string mesa = dir + "/quirks." + backend + ".png", spec = dir + "/quirks.reference-spec.png";
        auto a = lltest::run({lltest::bin("quirks"), "--backend", backend, "--output", mesa});
        auto b = lltest::run({lltest::bin("quirks"), "--backend", "reference", "--reference", "spec", "--output", spec});
        if (a.exit_code || a.signal || b.exit_code || b.signal) {
            std::printf("FAIL: quirks exited %d on %s, %d on the reference: %s%s\n", a.exit_code, backend.c_str(),
                        b.exit_code, a.err.c_str(), b.err.c_str());
            return 1;
        }
        const ll::Image ia = lltest::load(mesa), ib = lltest::load(spec);
        // Panels in a 4x3 grid, left to right, top to bottom (quirks.c).
        constexpr int kColumns = 4, kRows = 3, kPanels = kColumns * kRows;
        const int pw = ia.width / kColumns, ph = ia.height / kRows;
        long long differing[kPanels] = {};
        for (int y = 0; y < ia.height; y++)
            for (int x = 0; x < ia.width; x++) {
                const size_t at = (static_cast<size_t>(y) * ia.width + x) * 3;
                if (std::memcmp(&ia.rgb[at], &ib.rgb[at], 3) != 0) differing[(y / ph) * kColumns + x / pw]++;
            }
        // The quirks with a panel, in the table's order (the others show
        // only in what queries read back: quirk-output state-queries).
        std::vector<ll::ref::Quirk> table;
        for (const auto &q : ll::ref::quirk_table())
            if (!q.queries_only) table.push_back(q);
        int failures = 0;
        FILE *evidence = std::fopen((dir + "/quirks.tsv").c_str(), "w");
        for (int panel = 0; panel < kPanels; panel++) {
            const bool quirk = panel < static_cast<int>(table.size());
            // A quirk this release of Mesa does not have: Mesa follows GL
            // 2.1 in its panel, as --reference spec does.
            const bool here = quirk && ll::ref::quirk_in(this_target(), table[panel].id);
            const bool ok = here ? differing[panel] > 0 : differing[panel] == 0;
            failures += !ok;
            if (quirk) {
                // The panel alone, Mesa's and --reference spec's, for the report.
                auto crop = [&](const ll::Image &from, const std::string &path) {
                    ll::Image p;
                    p.width = pw;
                    p.height = ph;
                    for (int y = 0; y < p.height; y++) {
                        const size_t row = (static_cast<size_t>(y + (panel / kColumns) * ph) * from.width +
                                            static_cast<size_t>((panel % kColumns) * pw)) * 3;
                        p.rgb.insert(p.rgb.end(), from.rgb.begin() + static_cast<long>(row),
                                     from.rgb.begin() + static_cast<long>(row + static_cast<size_t>(p.width) * 3));
                    }
                    ll::write_image(p, path);
                    return path;
                };
                const std::string stem = dir + "/panel-" + std::to_string(panel + 1);
                write_quirk_evidence(evidence, backend, "quirks", table[panel],
                                     "panel " + std::to_string(panel + 1) + ": " + std::to_string(differing[panel]) +
                                         " pixels differ between " + backend + " and --reference spec",
                                     crop(ia, stem + "." + backend + ".png"), crop(ib, stem + ".spec.png"));
            }
            std::printf("%s: panel %d (%s): %lld pixels differ between %s and --reference spec (%s)\n",
                        ok ? "ok" : "FAIL", panel + 1, quirk ? table[panel].name : "no quirk", differing[panel],
                        backend.c_str(),
                        here    ? "Mesa departs from GL 2.1 here: some must"
                        : quirk ? ("Mesa " + this_release() + " follows GL 2.1 here: none may").c_str()
                                : "none may");
        }
        if (evidence) std::fclose(evidence);
        std::printf("%d passed, %d failed\n", kPanels - failures, failures);
        return failures ? 1 : 0;
    }
    g_phong = argc == 5 && std::string(argv[1]) == "phong";
    if (argc != 4 && !g_phong) {
        std::fprintf(stderr, "usage: test_conformance [phong] <program> <backend> <driver> | gl-errors | "
                             "same-output <program> <backend> | quirk-output <program> <backend> | "
                             "quirks-spec <backend>\n");
        return 2;
    }
    g_program = argv[g_phong ? 2 : 1];
    g_backend = argv[g_phong ? 3 : 2];
    g_driver = argv[g_phong ? 4 : 3];
    return RUN_ALL_TESTS();
}
