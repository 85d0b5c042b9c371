// --shading phong on the reference (issue 9, item 3, its reference half):
// materials' highlight, Gouraud against Phong. Measured (900x900, the
// 200x200 window around the brightest blue pixel; blue is the specular
// term alone there, the material's diffuse blue being 0):
//   brightest blue     Gouraud 224, Phong 229
//   pixels blue >= 200 Gouraud 126, Phong 444
//   the blue >= 128 region's boundary, sd/mean of its radius: Gouraud
//   0.059 (the triangles' corners show), Phong 0.020 (a disc)
// The test wants Phong brighter, its bright core larger, and its boundary at
// least twice as round. A flat-shaded draw is the same with either (Phong
// replaces Gouraud's interpolation only).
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

TEST(Shading, PhongsHighlightIsBrighterAndRounder) {
    const std::string dir = lltest::fresh_dir("shading");
    auto g = lltest::run({lltest::bin("materials"), "--backend", "reference", "--output", dir + "/gouraud.png"}, dir);
    auto p = lltest::run({lltest::bin("materials"), "--backend", "reference", "--shading", "phong", "--output",
                          dir + "/phong.png"},
                         dir);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    ASSERT_EQ(p.exit_code, 0) << p.err;
    const Highlight gh = measure(lltest::load(dir + "/gouraud.png")), ph = measure(lltest::load(dir + "/phong.png"));
    EXPECT_GT(ph.max_blue, gh.max_blue) << "Phong's highlight is not brighter";
    EXPECT_GT(ph.core, gh.core) << "Phong's bright core is not larger";
    EXPECT_LT(ph.roundness * 2, gh.roundness) << "Phong " << ph.roundness << ", Gouraud " << gh.roundness;
}

TEST(Shading, FlatStaysFlat) {
    const std::string dir = lltest::fresh_dir("shading-flat");
    auto g = lltest::run({lltest::bin("flat-smooth"), "--backend", "reference", "--output", dir + "/g.png"}, dir);
    auto p = lltest::run(
        {lltest::bin("flat-smooth"), "--backend", "reference", "--shading", "phong", "--output", dir + "/p.png"},
        dir);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_EQ(lltest::load(dir + "/g.png").rgb, lltest::load(dir + "/p.png").rgb);
}

}  // namespace
