// test_conformance CHECK [PROGRAM] [BACKEND-DRIVER]: a conformance check of
// one program on one Mesa configuration (osmesa or egl; GALLIUM_DRIVER
// llvmpipe or softpipe) against the reference. The checks:
//
//   pixels PROGRAM CONFIG        its image on Mesa against the reference's,
//                                pixel by pixel
//   phong-pixels PROGRAM CONFIG  the same under --shading phong on both
//                                sides: Mesa's per-pixel shading (lightlab's
//                                GLSL program, common/teach/phong_glsl.cpp)
//                                against the reference's (light_vertex at
//                                every fragment, reference/raster.cpp)
//   same-output PROGRAM CONFIG   its printed lines, Mesa's and the
//                                reference's, line for line
//   quirk-output PROGRAM CONFIG  the same, and --reference spec's differ from
//                                Mesa's exactly on the lines marked with a quirk
//   quirks-spec PROGRAM CONFIG   --reference spec's image differs from Mesa's
//                                in each quirk's panel and nowhere else
//   gl-errors PROGRAM            the same lines on every backend as
//                                tests/conformance/PROGRAM.expected and .reports
//   readme-quirks                the README's quirk table is reference/quirks.cpp's
//
// The goal of pixels is bit-identical images, which llvmpipe (osmesa and
// egl) reaches for every program; where softpipe does not,
// conformance_expected.h holds the tightest bound that holds and the reason
// for the differing pixels. A failure leaves the Mesa image, the reference
// image and the error image (green equal, yellow 1 LSB, red more) in the
// build tree and prints their paths.
#include "conformance_checks.h"
#include "conformance_expected.h"

#include "../common/backends/backend.h"
#include "../common/image/compare.h"
#include "../common/image/image.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

namespace {

std::string g_program, g_backend, g_driver;
bool g_phong = false;  // --shading phong on both sides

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

int run_pixels(const CheckArgs &a) {
    g_program = a.program, g_backend = a.backend, g_driver = a.driver;
    return RUN_ALL_TESTS();
}
int run_phong_pixels(const CheckArgs &a) {
    g_phong = true;
    return run_pixels(a);
}

struct Check {
    const char *name;
    bool program, config;  // which arguments it takes
    int (*run)(const CheckArgs &);
};
const Check kChecks[] = {
    {"pixels", true, true, run_pixels},
    {"phong-pixels", true, true, run_phong_pixels},
    {"same-output", true, true, check_same_output},
    {"quirk-output", true, true, check_quirk_output},
    {"quirks-spec", true, true, check_quirks_spec},
    {"gl-errors", true, false, check_gl_errors},
    {"readme-quirks", false, false, check_readme_quirks},
};

int usage() {
    std::fprintf(stderr, "usage: test_conformance CHECK [PROGRAM] [BACKEND-DRIVER], CHECK one of:");
    for (const Check &c : kChecks)
        std::fprintf(stderr, " %s%s%s", c.name, c.program ? " PROGRAM" : "", c.config ? " BACKEND-DRIVER" : "");
    std::fprintf(stderr, " (e.g. test_conformance pixels spotlight osmesa-llvmpipe)\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // The quirks of the Mesa on this machine (LIGHTLAB_MESA_VERSION for the
    // programs started here, and this_target() for this test's own
    // expectations).
    ll::resolve_reference_target("mesa", true);
    if (argc < 2) return usage();
    for (const Check &c : kChecks) {
        if (argv[1] != std::string(c.name)) continue;
        if (argc != 2 + c.program + c.config) return usage();
        CheckArgs a;
        if (c.program) a.program = argv[2];
        if (c.config) {
            const std::string config = argv[2 + c.program];
            const size_t dash = config.find('-');
            if (dash == std::string::npos) return usage();
            a.backend = config.substr(0, dash);
            a.driver = config.substr(dash + 1);
        }
        return c.run(a);
    }
    return usage();
}
