// --explain: the numbers add up. For a demo, at its
// probe pixels (probes.h) and at 20 random pixels the program drew on (a
// fixed seed), on osmesa, egl and the reference, --explain-json's file:
//  1. each lit vertex: its terms, emission + global ambient + Σ attenuation
//     · spot · (ambient + diffuse + specular), give its `sum`, and the sum
//     clamped to [0,1] is its `colour`;
//  2. the weights applied to the vertices' colours give the fragment's
//     `interpolated` colour, which is its `colour` (no fog or secondary
//     colour in the demos); under GL_FLAT the colour is the provoking
//     vertex's, exactly;
//  3. the last written fragment's `written` is `value`, which is the
//     reference image's pixel;
//  4. on Mesa, `mesa.value` is Mesa's own image's pixel and `mesa.equal`
//     says whether it is the reference's;
//  5. each lit vertex's exact colour (the same equation in double) is its
//     colour within the rounding (kExactTolerance);
//  6. the vectors at the pixel (at_pixel, what lightlab-figures' diagrams
//     are drawn from) are what their definitions make them (check_at_pixel).
// Tolerances: the reference sums the terms in float, in Mesa's order; the
// test sums the printed values (6 significant digits) in double: 2e-5 for
// sums of values up to about 2. The weights are double barycentrics of the
// float window positions, against the float plane equations llvmpipe's
// setup uses: 2e-5 too (the planes' own rounding over a 900-pixel image).
#include "json.h"
#include "probes.h"
#include "support.h"

#include <glm/glm.hpp>
#include <algorithm>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

std::string g_demo;
size_t g_random_pixels = 20;  // the second argument, when given (cli.explain: fewer, under the sanitizers)
constexpr double kTermTolerance = 2e-5;
constexpr double kWeightTolerance = 2e-5;
// The exact column (the equation in double, std::pow) against the
// reference's floats (llvmpipe's pow polynomial): measured at most 4e-6 over
// the demos and the figure programs; 1e-4 leaves room, and still catches a
// wrong vector (object-space lighting with the eye's (0, 0, 1) moved a blue
// highlight by 0.37).
constexpr double kExactTolerance = 1e-4;

void check_vertex(const lltest::Json &v) {
    if (!v.has("terms") || v["terms"].kind == lltest::Json::Null) return;  // unlit, or made by the clipper
    const lltest::Json &terms = v["terms"];
    for (int k = 0; k < 3; k++) {
        double sum = terms["emission"].num(k) + terms["global_ambient"].num(k);
        for (const lltest::Json &l : terms["lights"].array)
            sum += l["attenuation"].number * l["spot"].number *
                   (l["ambient"].num(k) + l["diffuse"].num(k) + l["specular"].num(k));
        EXPECT_NEAR(sum, v["sum"].num(k), kTermTolerance) << "channel " << k << ": the terms do not add up";
        EXPECT_NEAR(std::fmin(1.0, std::fmax(0.0, sum)), v["colour"].num(k), kTermTolerance)
            << "channel " << k << ": the clamped sum is not the colour";
        EXPECT_NEAR(v["exact_colour"].num(k), v["colour"].num(k), kExactTolerance)
            << "channel " << k << ": the exact equation is not the reference's colour";
    }
}

// at_pixel (the diagrams' vectors): the interpolated position is the
// weights applied to the vertices' positions; N, L, V and H are unit; H is
// L + V normalised, R is N(2N·L) − L, a positional light's L points from
// the position to the light, and a spotlight's f_angatten is
// (V_light·V_obj)^a_l inside the cone, 0 outside. Each recomputed here
// from the printed values (6 significant digits: 1e-4 covers a few
// roundings of numbers up to about 3 and a normalisation).
constexpr double kVectorTolerance = 1e-4;

glm::dvec3 v3(const lltest::Json &j) { return glm::dvec3(j.num(0), j.num(1), j.num(2)); }

void expect_near(const glm::dvec3 &want, const glm::dvec3 &got, const char *what) {
    for (int k = 0; k < 3; k++) EXPECT_NEAR(want[k], got[k], kVectorTolerance) << what << ", component " << k;
}

int g_at_pixel_checked = 0;

void check_at_pixel(const lltest::Json &f) {
    g_at_pixel_checked++;
    const lltest::Json &a = f["at_pixel"];
    const glm::dvec3 n = v3(a["normal"]), p = v3(a["position"]);
    EXPECT_NEAR(glm::length(n), 1.0, kVectorTolerance) << "N is not unit";
    bool positions = a["space"].string == "eye" && f["weights"].kind != lltest::Json::Null;
    for (const lltest::Json &v : f["vertices"].array) positions &= v.has("eye");  // not one the clipper made
    if (positions) {
        glm::dvec3 interpolated(0);
        for (size_t i = 0; i < f["vertices"].size(); i++) {
            const lltest::Json &eye = f["vertices"][i]["eye"];
            interpolated += f["weights"].num(i) * glm::dvec3(eye.num(0), eye.num(1), eye.num(2)) / eye.num(3);
        }
        expect_near(interpolated, p, "the position is not the weights' mean of the vertices'");
    }
    for (const lltest::Json &l : a["lights"].array) {
        SCOPED_TRACE(l["light"].string);
        const glm::dvec3 L = v3(l["L"]), V = v3(l["V"]), H = v3(l["H"]), R = v3(l["R"]);
        EXPECT_NEAR(glm::length(L), 1.0, kVectorTolerance);
        EXPECT_NEAR(glm::length(V), 1.0, kVectorTolerance);
        expect_near(glm::normalize(L + V), H, "H is not (L + V)/|L + V|");
        expect_near(2.0 * glm::dot(n, L) * n - L, R, "R is not N(2N·L) - L");
        if (l["positional"].boolean)
            expect_near(glm::normalize(v3(l["light_position"]) - p), L, "L does not point at the light");
        if (l["spot"].kind == lltest::Json::Object) {
            const lltest::Json &s = l["spot"];
            const double cos_alpha = glm::dot(-L, glm::normalize(v3(s["direction"])));
            const double want = cos_alpha >= std::cos(glm::radians(s["cutoff"].number))
                                    ? std::pow(cos_alpha, s["exponent"].number)
                                    : 0.0;
            EXPECT_NEAR(want, s["f_angatten"].number, kVectorTolerance) << "f_angatten";
        }
    }
}

void check_explanation(const lltest::Json &e, const ll::Image &reference, const ll::Image *mesa, int x, int y) {
    int pixel[3];
    lltest::pixel(reference, x, y, pixel);
    for (int k = 0; k < 3; k++) EXPECT_EQ(e["value"].num(k), pixel[k]) << "value is not the image's pixel";
    const lltest::Json *last_written = nullptr;
    for (const lltest::Json &f : e["fragments"].array) {
        SCOPED_TRACE(f["call"].string);
        const lltest::Json &vs = f["vertices"];
        for (const lltest::Json &v : vs.array) check_vertex(v);
        if (vs.size() > 0 && vs[0].has("colour")) {
            if (f["weights"].kind == lltest::Json::Null) {
                const lltest::Json &p = vs[static_cast<size_t>(f["provoking_vertex"].number)];
                for (int k = 0; k < 3; k++) EXPECT_EQ(p["colour"].num(k), f["colour"].num(k)) << "GL_FLAT";
            } else {
                double weight_sum = 0;
                for (int k = 0; k < 3; k++) {
                    double c = 0;
                    for (size_t i = 0; i < vs.size(); i++) c += f["weights"].num(i) * vs[i]["colour"].num(k);
                    EXPECT_NEAR(c, f["interpolated"].num(k), kWeightTolerance);
                    EXPECT_NEAR(c, f["colour"].num(k), kWeightTolerance)
                        << "channel " << k << ": the weights do not give the fragment's colour";
                }
                for (size_t i = 0; i < vs.size(); i++) weight_sum += f["weights"].num(i);
                EXPECT_NEAR(weight_sum, 1.0, 1e-9);
            }
        }
        if (f.has("at_pixel")) check_at_pixel(f);
        if (f["written"].kind != lltest::Json::Null) last_written = &f;
    }
    if (last_written) {
        for (int k = 0; k < 3; k++)
            EXPECT_EQ((*last_written)["written"].num(k), e["value"].num(k)) << "the last written fragment";
    }
    EXPECT_FALSE(e["words"].string.empty());
    if (mesa) {
        ASSERT_TRUE(e.has("mesa")) << "a Mesa backend's explanation compares its pixel";
        int m[3];
        lltest::pixel(*mesa, x, y, m);
        for (int k = 0; k < 3; k++) EXPECT_EQ(e["mesa"]["value"].num(k), m[k]);
        EXPECT_EQ(e["mesa"]["equal"].boolean, m[0] == pixel[0] && m[1] == pixel[1] && m[2] == pixel[2]);
    }
}

TEST(Explain, TheNumbersAddUp) {
    // A folder of its own for each pixel count: cli.explain and explain.<demo>
    // may run at once on the same demo.
    const std::string dir = lltest::fresh_dir("explain/" + g_demo + "-" + std::to_string(g_random_pixels));
    auto base = lltest::run({lltest::bin(g_demo), "--backend", "reference", "--output", dir + "/reference.png"}, dir);
    ASSERT_EQ(base.exit_code, 0) << base.err;
    const ll::Image reference = lltest::load(dir + "/reference.png");
    // The pixels: the probes, then 20 the program drew on (not the
    // background's colour at (10,10)).
    std::vector<std::pair<int, int>> pixels;
    for (const Probe &p : probes_for(g_demo)) pixels.push_back({p.x, p.y});
    int background[3];
    lltest::pixel(reference, 10, 10, background);
    std::mt19937 random(20261215u + static_cast<unsigned>(g_demo.size()));
    for (int tries = 0; pixels.size() < probes_for(g_demo).size() + g_random_pixels && tries < 100000; tries++) {
        const int x = static_cast<int>(random() % reference.width), y = static_cast<int>(random() % reference.height);
        int rgb[3];
        lltest::pixel(reference, x, y, rgb);
        if (rgb[0] != background[0] || rgb[1] != background[1] || rgb[2] != background[2]) pixels.push_back({x, y});
    }
    ASSERT_EQ(pixels.size(), probes_for(g_demo).size() + g_random_pixels);
    // On Mesa the explanation is the reference's own (a second run there)
    // beside Mesa's pixel: the numbers are checked at every pixel on the
    // reference, and the Mesa path (the second run, Mesa's value, whether
    // the two agree) at the probes and the first four random pixels, not
    // at all twenty again on each Mesa backend.
    const size_t on_mesa = std::min(pixels.size(), probes_for(g_demo).size() + 4);
    for (const std::string &backend : lltest::backends({"reference"})) {
        for (size_t k = 0; k < (backend == "reference" ? pixels.size() : on_mesa); k++) {
            const auto [x, y] = pixels[k];
            SCOPED_TRACE(backend + " at " + std::to_string(x) + "," + std::to_string(y));
            const std::string json = dir + "/explain.json", out = dir + "/" + backend + ".png";
            auto r = lltest::run({lltest::bin(g_demo), "--backend", backend, "--output", out, "--explain",
                                  std::to_string(x) + "," + std::to_string(y), "--explain-json", json},
                                 dir);
            ASSERT_EQ(r.exit_code, 0) << r.err;
            EXPECT_NE(r.out.find("pixel (" + std::to_string(x) + "," + std::to_string(y) + ")"), std::string::npos);
            lltest::Json e;
            try {
                e = lltest::parse_json(lltest::slurp(json));
            } catch (const std::exception &ex) {
                FAIL() << ex.what();
            }
            const ll::Image mesa = lltest::load(out);
            check_explanation(e, reference, backend == "reference" ? nullptr : &mesa, x, y);
            if (backend != "reference") {
                EXPECT_NE(r.out.find(std::string("on ") + backend + " the pixel is"), std::string::npos);
            }
        }
    }
    // Every demo lights its triangles: the vectors were there to check.
    EXPECT_GT(g_at_pixel_checked, 0) << "no fragment had its vectors at the pixel (at_pixel)";
}

}  // namespace

int main(int argc, char **argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: test_explain DEMO [RANDOM_PIXELS]\n");
        return 2;
    }
    g_demo = argv[1];
    if (argc == 3) g_random_pixels = static_cast<size_t>(std::atoi(argv[2]));
    return RUN_ALL_TESTS();
}
