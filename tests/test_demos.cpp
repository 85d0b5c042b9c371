// test_demos <demo>: one slide program on every backend.
// test_demos --textbook <program>: an unchanged course program
// (tests/textbook): the backends and freeglut only; it has neither the
// slides' 900x900 window nor probes.
//  - osmesa, egl and glfw (under Xvfb) give identical images of the right size;
//  - --size is obeyed;
//  - probe pixels have the values the GL lighting equation gives (probes.h);
//  - the same slide program built with freeglut, libGLU and libGL and run
//    under Xvfb gives an identical image.
// A failing comparison leaves both images and an error image (green equal,
// yellow 1 LSB, red more) in the build tree and prints their paths.
#include "../common/image/compare.h"
#include "probes.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

std::string g_demo;
bool g_textbook = false;

std::string render(const std::string &backend, const std::string &dir,
                   const std::vector<std::string> &extra = {}) {
    const std::string out = dir + "/" + g_demo + "." + backend + ".png";
    std::vector<std::string> argv = {lltest::bin(g_demo), "--backend", backend, "--output", out};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto r = lltest::run(argv);
    EXPECT_EQ(r.exit_code, 0) << g_demo << " --backend " << backend << " failed:\n" << r.err;
    return out;
}

// Identical, or a failure that names where the images are.
void expect_identical(const std::string &a, const std::string &b, const std::string &dir) {
    auto ia = lltest::load(a), ib = lltest::load(b);
    ll::CompareReport r;
    try {
        r = ll::compare_images(ia, ib, a, b);
    } catch (const std::exception &e) {
        FAIL() << e.what();
    }
    std::printf("%s vs %s: %lld of %lld pixels identical, max error %d LSB\n", a.c_str(),
                b.c_str(), r.identical, r.pixels, r.max_error_lsb);
    if (r.identical != r.pixels) {
        const std::string diff = dir + "/" + g_demo + ".error.png";
        ll::write_image(ll::error_image(ia, ib), diff);
        ADD_FAILURE() << a << " and " << b << " differ:\n"
                      << ll::format_report(r) << "error image: " << diff;
    }
}

TEST(Demo, BackendsGiveIdenticalImagesOfTheRightSize) {
    const std::string dir = lltest::fresh_dir("demos/" + g_demo);
    std::vector<std::string> files;
    for (const std::string &b : lltest::mesa_backends()) files.push_back(render(b, dir));
    files.push_back(render("glfw", dir));
    // Every slide program asks for glutInitWindowSize(900, 900); the
    // textbook programs for their own sizes, which the backends share.
    const ll::Image first = lltest::load(files[0]);
    const int width = g_textbook ? first.width : 900, height = g_textbook ? first.height : 900;
    for (const auto &f : files) {
        auto img = lltest::load(f);
        EXPECT_EQ(img.width, width) << f;
        EXPECT_EQ(img.height, height) << f;
    }
    for (size_t i = 1; i < files.size(); i++) expect_identical(files[0], files[i], dir);
}

TEST(Demo, SizeOptionSetsTheFramebuffer) {
    const std::string dir = lltest::fresh_dir("demos/" + g_demo + "-size");
    for (const std::string &backend : lltest::mesa_backends()) {
        auto img = lltest::load(render(backend, dir, {"--size", "320x200"}));
        EXPECT_EQ(img.width, 320) << backend;
        EXPECT_EQ(img.height, 200) << backend;
    }
}

TEST(Demo, ProbesMatchTheLightingEquation) {
    const auto &probes = probes_for(g_demo);
    ASSERT_FALSE(probes.empty()) << g_demo << " has no probes: add them to tests/probes.h";
    const std::string dir = lltest::fresh_dir("demos/" + g_demo + "-probes");
    std::vector<std::string> backends = lltest::mesa_backends();
    backends.push_back("glfw");
    for (const std::string &backend : backends) {
        const std::string file = render(backend, dir);
        auto img = lltest::load(file);
        for (const Probe &p : probes) {
            int got[3];
            lltest::pixel(img, p.x, p.y, got);
            bool ok = true;
            for (int c = 0; c < 3; c++) ok &= std::abs(got[c] - p.rgb[c]) <= p.tolerance;
            EXPECT_TRUE(ok) << "Probe at (" << p.x << "," << p.y << ") in " << file << ": expected ("
                            << p.rgb[0] << "," << p.rgb[1] << "," << p.rgb[2] << ") ±"
                            << p.tolerance << ", observed (" << got[0] << "," << got[1] << ","
                            << got[2] << ")\n  derivation: " << p.why;
        }
    }
}

#ifdef LIGHTLAB_HAVE_FREEGLUT
TEST(Demo, IdenticalToTheProgramOnFreeglut) {
    const std::string dir = lltest::fresh_dir("demos/" + g_demo + "-freeglut");
    const std::string fg = dir + "/" + g_demo + ".freeglut.ppm";
    auto r = lltest::run({lltest::bin("freeglut-" + g_demo)}, dir, {{"LIGHTLAB_CAPTURE", fg}});
    ASSERT_EQ(r.exit_code, 0) << "freeglut-" << g_demo
                              << " failed (it needs an X display: ctest runs it under xvfb-run):\n"
                              << r.err;
    expect_identical(fg, render(lltest::headless(), dir), dir);
}
#endif

}  // namespace

int main(int argc, char **argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc == 3 && std::string(argv[1]) == "--textbook") {
        g_textbook = true;
        g_demo = argv[2];
        ::testing::GTEST_FLAG(filter) = "Demo.BackendsGiveIdenticalImagesOfTheRightSize:Demo.IdenticalTo*";
    } else if (argc == 2) {
        g_demo = argv[1];
    } else {
        std::fprintf(stderr, "usage: test_demos <demo> | --textbook <program> [gtest options]\n");
        return 2;
    }
    return RUN_ALL_TESTS();
}
