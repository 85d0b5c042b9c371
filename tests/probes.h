// Probe pixels for every demo, with values derived by hand from the GL
// lighting equation (GL 2.1 §2.14.1):
//
//   c = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + (N·L_i)·d_cm·d_cli
//                                            + (f_i)(N·H_i)^s_rm·s_cm·s_cli]
//
// The scene (every demo): gluLookAt from (0,1,1) to the origin, y up, so a
// world point p is at eye (p.x, √½(p.y−p.z), √½(p.y+p.z−2)) and a world
// direction d at (d.x, √½(d.y−d.z), √½(d.y+d.z)). glOrtho(±2): a 900x900
// image maps eye x,y to pixel x = (x/2+1)·450, row = 899 − ⌊(y/2+1)·450⌋.
// GL_LIGHT0 at world (2,2,2,1) is at eye (2, 0, √2). The sphere's centre is
// at eye (0, 0, −√2); its pixel (x,y) has eye normal (x_e, y_e, √(1−x_e²−y_e²)).
// The material defaults: a_cm = 0.2, d_cm = 0.8, s_cm = 0; a_cs = 0.2.
// Colour → 8 bits: round(255·c).
#pragma once

#include <string>
#include <vector>

struct Probe {
    int x, y;        // image coordinates, top row 0
    int rgb[3];      // expected value
    int tolerance;   // allowed |observed − expected| per channel, in LSB
    const char *why; // the derivation, printed when the probe fails
};

// Three kinds of probe recur:
//  BACKGROUND (10,10): nothing drawn; the clear colour (1,1,1) → 255. Exact.
//  SHADOW (294,605): eye normal (−0.691, −0.691, 0.212); N·L < 0 for every
//    light of every demo but spotlight (LIGHT0: ∝ −1.78; light-position's
//    LIGHT1 at eye (2,−2.121,0.707): ∝ −0.47; its LIGHT2, direction
//    (0,0.707,0.707): −0.34), with enough margin that the whole triangle's
//    vertices are unlit too, so Gouraud interpolates a constant: only
//    e_cm + a_cm·a_cs remains. Exact.
//  POLE (450,609): the sphere's top pole, a vertex: object (0,0,1), eye
//    position (0,−0.707,−0.707), eye normal (0,−0.707,0.707), at window
//    (450.0, 290.9). L to LIGHT0 = (2, 0.707, 2.121)/3, so N·L = 1/3.
//    The pixel centre (450.5, 290.5) is 0.64 px from the vertex and the
//    colour there changes by at most ~1.2 LSB per pixel, so ±2 LSB.
inline const std::vector<Probe> &probes_for(const std::string &demo) {
    static const std::vector<Probe> none;
#define BACKGROUND {10, 10, {255, 255, 255}, 0, "background: the clear colour 1.0 → 255"}
    static const struct {
        const char *demo;
        std::vector<Probe> probes;
    } table[] = {
        {"light-colors",
         {BACKGROUND,
          {294, 605, {10, 10, 10}, 0, "shadow: a_cm·a_cs = 0.2·0.2 = 0.04 → 10.2 → 10"},
          {450, 609, {78, 78, 78}, 2, "pole: 0.04 + d_cm·(N·L) = 0.04 + 0.8/3 = 0.3067 → 78.2"}}},
        {"light-position",
         {BACKGROUND,
          {294, 605, {10, 10, 10}, 0, "shadow: both lights have N·L < 0: 0.04 → 10"},
          {450, 609, {154, 154, 154}, 2,
           "pole: LIGHT1 at eye (2,−2.121,0.707): L = (2,−1.414,1.414)/2.828, N·L = 0.7071 → "
           "0.8·0.7071 = 0.5657; LIGHT2 from eye (0,0.707,0.707): N·L = 0; 0.04 + 0.5657 = "
           "0.6057 → 154.4"}}},
        {"attenuation",
         {BACKGROUND,
          {294, 605, {10, 10, 10}, 0,
           "shadow: 0.04 → 10 (the light's ambient is black, so attenuation has nothing to scale)"},
          {450, 609, {38, 38, 38}, 2,
           "pole: d = |L| = 3, f_radatten = 1/(0.5 + 0.2·3 + 0.15·9) = 0.4082; 0.04 + "
           "0.4082·0.8/3 = 0.1488 → 37.95"}}},
        {"spotlight",
         {BACKGROUND,
          {461, 672, {10, 10, 10}, 0,
           "shadow (461,672), eye normal (0.051,−0.989,0.140): N·L < 0 for LIGHT0 (∝ −0.53) and "
           "for the spot at eye (−2,0,−1.414) (∝ −1.1): 0.04 → 10"},
          {450, 609, {78, 78, 78}, 2,
           "pole: LIGHT0 as light-colors; the spot's L = (−2,0.707,−0.707)/2.236 gives N·L = "
           "−0.447 < 0: 0.3067 → 78.2"}}},
        {"global-ambient",
         {BACKGROUND,
          {294, 605, {46, 46, 46}, 0, "shadow: a_cm·a_cs = 0.2·0.9 = 0.18 → 45.9 → 46"},
          {450, 609, {114, 114, 114}, 2, "pole: 0.18 + 0.8/3 = 0.4467 → 113.9"}}},
        {"emission",
         {BACKGROUND,
          {294, 605, {74, 74, 74}, 0, "shadow: e_cm + a_cm·a_cs = 0.25 + 0.04 = 0.29 → 73.95 → 74"},
          {450, 609, {142, 142, 142}, 2, "pole: 0.29 + 0.8/3 = 0.5567 → 141.95"}}},
        {"materials",
         {BACKGROUND,
          {294, 605, {116, 116, 0}, 0,
           "shadow: a_cm·a_cs = (0.65,0.65,0)·0.7 = 0.455 → 116.0; blue 0"},
          {450, 609, {171, 171, 0}, 2,
           "pole: 0.455 + 0.65/3 = 0.6717 → 171.3; specular: H = normalize(L + (0,0,1)) = "
           "(0.361,0.128,0.924), N·H = 0.563, 0.563^65 ≈ 6e−17 → 0"}}},
        {"transparency",
         {BACKGROUND,
          {294, 605, {128, 128, 144}, 1,
           "shadow of the outer sphere over white, blended once (its front is drawn before its "
           "back, which then fails GL_LESS): src = a_cm·a_cs = (0,0,0.13) → 33, alpha = 0.5 → "
           "128; src·(1−A) + dst·A = (0,0,33)·127/255 + 255·128/255 = (128,128,144.4). ±1: "
           "llvmpipe blends in 8-bit fixed point"},
          {450, 609, {128, 128, 172}, 2,
           "outer pole over white: src = (0, 0, 0.13 + 0.65/3 = 0.3467 → 88), specular "
           "0.563^65 ≈ 0; (0,0,88)·127/255 + 128 = (128,128,171.8); ±2: the pole's "
           "interpolation (see POLE) and 8-bit blending"}}},
        {"flat-smooth",
         {BACKGROUND,
          {294, 605, {74, 74, 74}, 0, "shadow: every vertex around is unlit: 0.25 + 0.04 = 0.29 → 74"},
          {460, 609, {151, 151, 151}, 0,
           "GL_FLAT: (460,609) lies in the top strip's first triangle (vertices 1, 0, 2: window "
           "(467.7,291.4), (450,290.9), (467.4,289.4)), which takes vertex 2's colour: vertex 2 "
           "= (cos 9°·sin 4.5°, −sin 9°·sin 4.5°, cos 4.5°) = (0.0775,−0.0123,0.9969), eye normal "
           "(0.0775,−0.7136,0.6962), L = (1.9225,0.7136,2.1322)/2.9583, N·L = 0.3800; 0.29 + "
           "0.8·0.3800 = 0.5940 → 151.48. Exact: one colour fills the triangle"}}},
    };
#undef BACKGROUND
    for (auto &row : table)
        if (demo == row.demo) return row.probes;
    return none;
}
