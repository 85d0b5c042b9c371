// test_conformance's bounds: where Mesa's image is not bit-identical to the
// reference's, the tightest bound that holds, measured, and the reason for
// the differing pixels (data: one entry a program and configuration).
#pragma once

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

// softpipe is a float scanline rasterizer with its own edge rule that steps
// attributes per quad and blends in float; the reference follows
// llvmpipe, so against softpipe a few pixels differ by 1 LSB wherever the
// colour lies near a rounding boundary, and edge pixels may belong to the
// other triangle.
#define SOFTPIPE_EDGES "softpipe: 1 LSB where 255·c is near a half-integer (per-quad stepping, float division by w)"
const Expected kExpected[] = {
    // ---- llvmpipe (osmesa and egl): every program bit-identical but two:
    // a known Mesa bug lightlab-fuzz found and kept as a test (see the
    // program), and one pixel of polyhedra (and on 25.0 one of eight-lights).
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
#define EIGHT_LIGHTS_25_0                                                                                     \
    "measured on Mesa 25.0: one pixel of the sphere lit by all eight lights, (220,137), where the "            \
    "reference's red is exactly 155.5/255 and rounds up; 25.0's llvmpipe is an ulp under it and rounds down "   \
    "(22.3 and 26.2 agree with the reference); not yet traced to its stage"
    {"eight-lights", "osmesa-llvmpipe", 1, 1, EIGHT_LIGHTS_25_0, "25.0"},
    {"eight-lights", "egl-llvmpipe", 1, 1, EIGHT_LIGHTS_25_0, "25.0"},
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
    // Measured: 3 pixels on 22.3 and 25.0 (osmesa and egl), 4 on 26.2 (egl).
    {"eight-lights", "osmesa-softpipe", 4, 1, SOFTPIPE_EDGES, "26.2"},
    {"eight-lights", "osmesa-softpipe", 3, 1, SOFTPIPE_EDGES},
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
