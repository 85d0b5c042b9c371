// --shading phong: materials' highlight, Gouraud against
// Phong, on each backend: the reference (light_vertex per fragment) and
// Mesa's osmesa and egl (lightlab's GLSL program, common/teach/phong_glsl.cpp,
// against GL's own Gouraud there). Measured (900x900, the 200x200 window
// around the brightest blue pixel; blue is the specular term alone there,
// the material's diffuse blue being 0), the same on all three:
//   brightest blue     Gouraud 224, Phong 229
//   pixels blue >= 200 Gouraud 126, Phong 444
//   the blue >= 128 region's boundary, sd/mean of its radius: Gouraud
//   0.059 (the triangles' corners show), Phong 0.020 (a disc)
// The same numbers because llvmpipe's Gouraud and Phong are the reference's
// bit for bit here (conformance.materials.*, conformance.phong.materials.*).
// The test wants Phong brighter, its bright core larger, and its boundary at
// least twice as round. A flat-shaded draw is the same with either (Phong
// replaces Gouraud's interpolation only; on Mesa GL draws GL_FLAT itself).
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

struct Highlight {
    int max_blue = 0, core = 0;
    double roundness = 0;  // sd/mean of the boundary's distance from the centroid
};

Highlight measure(const ll::Image &img) {
    Highlight h;
    int bx = 0, by = 0;
    for (int y = 0; y < img.height; y++)
        for (int x = 0; x < img.width; x++) {
            int rgb[3];
            lltest::pixel(img, x, y, rgb);
            if (rgb[0] == 255 && rgb[1] == 255 && rgb[2] == 255) continue;  // the white background
            if (rgb[2] > h.max_blue) h.max_blue = rgb[2], bx = x, by = y;
        }
    auto blue = [&](int x, int y) {
        int rgb[3];
        lltest::pixel(img, x, y, rgb);
        return rgb[2];
    };
    std::vector<std::pair<int, int>> region;
    for (int y = by - 100; y < by + 100; y++)
        for (int x = bx - 100; x < bx + 100; x++) {
            const int b = blue(x, y);
            h.core += b >= 200;
            if (b >= 128) region.push_back({x, y});
        }
    double cx = 0, cy = 0;
    for (auto &p : region) cx += p.first, cy += p.second;
    cx /= region.size(), cy /= region.size();
    std::vector<double> r;
    for (auto &[x, y] : region)
        if (blue(x + 1, y) < 128 || blue(x - 1, y) < 128 || blue(x, y + 1) < 128 || blue(x, y - 1) < 128)
            r.push_back(std::hypot(x - cx, y - cy));
    double mean = 0, var = 0;
    for (double v : r) mean += v;
    mean /= r.size();
    for (double v : r) var += (v - mean) * (v - mean);
    h.roundness = std::sqrt(var / r.size()) / mean;
    return h;
}

class Shading : public ::testing::TestWithParam<std::string> {};

TEST_P(Shading, PhongsHighlightIsBrighterAndRounder) {
    const std::string backend = GetParam();
    const std::string dir = lltest::fresh_dir("shading-" + backend);
    auto g = lltest::run({lltest::bin("materials"), "--backend", backend, "--output", dir + "/gouraud.png"}, dir);
    auto p = lltest::run({lltest::bin("materials"), "--backend", backend, "--shading", "phong", "--output",
                          dir + "/phong.png"},
                         dir);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_EQ(p.err, "") << "no warning: every draw of materials is Phong-shaded";
    const Highlight gh = measure(lltest::load(dir + "/gouraud.png")), ph = measure(lltest::load(dir + "/phong.png"));
    EXPECT_GT(ph.max_blue, gh.max_blue) << "Phong's highlight is not brighter";
    EXPECT_GT(ph.core, gh.core) << "Phong's bright core is not larger";
    EXPECT_LT(ph.roundness * 2, gh.roundness) << "Phong " << ph.roundness << ", Gouraud " << gh.roundness;
    // The measured numbers themselves (above): the same on every backend.
    EXPECT_EQ(gh.max_blue, 224);
    EXPECT_EQ(ph.max_blue, 229);
    EXPECT_EQ(gh.core, 126);
    EXPECT_EQ(ph.core, 444);
}

TEST_P(Shading, FlatStaysFlat) {
    const std::string backend = GetParam();
    const std::string dir = lltest::fresh_dir("shading-flat-" + backend);
    auto g = lltest::run({lltest::bin("flat-smooth"), "--backend", backend, "--output", dir + "/g.png"}, dir);
    auto p = lltest::run(
        {lltest::bin("flat-smooth"), "--backend", backend, "--shading", "phong", "--output", dir + "/p.png"}, dir);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_EQ(lltest::load(dir + "/g.png").rgb, lltest::load(dir + "/p.png").rgb);
}

INSTANTIATE_TEST_SUITE_P(Backends, Shading, ::testing::ValuesIn(lltest::backends({"reference"})));

// Where Phong does not apply the Mesa image is GL's own, byte for byte: an
// unlit program (lines and points, unlit-constant) and one whose lit draws
// are all GL_FLAT are the same with --shading phong as without.
TEST(ShadingOnMesa, UnlitAndFlatAreGlsOwn) {
    const std::string dir = lltest::fresh_dir("shading-unlit");
    for (const char *program : {"lines-points", "unlit-constant", "flat-smooth"})
        for (const std::string &backend : lltest::mesa_backends()) {
            SCOPED_TRACE(std::string(program) + " on " + backend);
            const std::string g = dir + "/" + program + "." + backend + ".png", p = dir + "/" + program + ".phong.png";
            auto a = lltest::run({lltest::bin(program), "--backend", backend, "--output", g}, dir);
            auto b = lltest::run({lltest::bin(program), "--backend", backend, "--shading", "phong", "--output", p}, dir);
            ASSERT_EQ(a.exit_code, 0) << a.err;
            ASSERT_EQ(b.exit_code, 0) << b.err;
            EXPECT_EQ(lltest::load(g).rgb, lltest::load(p).rgb);
        }
}

}  // namespace
