// lightlab-sweep: the sweep of materials over
// GL_FRONT.GL_SHININESS=5,10,20,65,128 gives, cell by cell, the pixels of
// five builds of the slide program with those shininess values
// (tests/sweep/cases.txt), on osmesa and the reference; the grid holds each
// cell where its layout says, pixel for pixel; two runs give the same bytes.
// No tolerance: a cell is the program run with --set, which makes the very
// call the changed source makes.
#include "json.h"
#include "support.h"

#include <gtest/gtest.h>

#include <map>

namespace {

const int kValues[] = {5, 10, 20, 65, 128};

TEST(Sweep, CellsAreTheChangedSourcesAndTheGridHoldsThem) {
    const std::string dir = lltest::fresh_dir("sweep");
    for (const std::string &backend : {lltest::headless(), std::string("reference")}) {
        SCOPED_TRACE(backend);
        const std::string cells = dir + "/cells-" + backend, grid = dir + "/grid-" + backend + ".png";
        auto r = lltest::run({lltest::bin("lightlab-sweep"), "materials", "--cols",
                              "GL_FRONT.GL_SHININESS=5,10,20,65,128", "--backend", backend, "--cell", "200x200",
                              "--cells", cells, "--layout", dir + "/layout.json", "--output", grid,
                              "--title", "Reflexão especular: n_s"},
                             dir);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const lltest::Json layout = lltest::parse_json(lltest::slurp(dir + "/layout.json"));
        const ll::Image g = lltest::load(grid);
        ASSERT_EQ(layout["cells"].size(), 5u);
        for (int k = 0; k < 5; k++) {
            SCOPED_TRACE("n_s = " + std::to_string(kValues[k]));
            const std::string built = dir + "/built-" + std::to_string(kValues[k]) + ".png";
            auto b = lltest::run({lltest::bin("sweep-shininess-" + std::to_string(kValues[k])), "--backend", backend,
                                  "--size", "200x200", "--output", built},
                                 dir);
            ASSERT_EQ(b.exit_code, 0) << b.err;
            const ll::Image cell = lltest::load(cells + "/cell-0-" + std::to_string(k) + ".png");
            const ll::Image source = lltest::load(built);
            EXPECT_EQ(cell.rgb, source.rgb) << "the cell is not the build with this shininess";
            const lltest::Json &at = layout["cells"][k];
            const int x0 = static_cast<int>(at["x"].number), y0 = static_cast<int>(at["y"].number);
            int differing = 0;
            for (int y = 0; y < 200; y++)
                for (int x = 0; x < 200; x++) {
                    int a[3], c[3];
                    lltest::pixel(g, x0 + x, y0 + y, a);
                    lltest::pixel(cell, x, y, c);
                    differing += a[0] != c[0] || a[1] != c[1] || a[2] != c[2];
                }
            EXPECT_EQ(differing, 0) << "the grid's cell at (" << x0 << "," << y0 << ")";
        }
        auto again = lltest::run({lltest::bin("lightlab-sweep"), "materials", "--cols",
                                  "GL_FRONT.GL_SHININESS=5,10,20,65,128", "--backend", backend, "--cell", "200x200",
                                  "--output", dir + "/again.png", "--title", "Reflexão especular: n_s"},
                                 dir);
        ASSERT_EQ(again.exit_code, 0) << again.err;
        EXPECT_EQ(lltest::slurp(grid), lltest::slurp(dir + "/again.png")) << "two runs, other bytes";
    }
}

// --supersample 2: each cell is the program rendered at twice the size, each
// 2x2 block averaged (rounded to nearest), computed here independently.
TEST(Sweep, SupersampleAveragesALargerRender) {
    const std::string dir = lltest::fresh_dir("sweep-supersample");
    auto r = lltest::run({lltest::bin("lightlab-sweep"), "materials", "--cols", "GL_FRONT.GL_SHININESS=65",
                          "--backend", "reference", "--cell", "200x200", "--supersample", "2", "--cells",
                          dir + "/cells", "--output", dir + "/grid.png"},
                         dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto big = lltest::run({lltest::bin("sweep-shininess-65"), "--backend", "reference", "--size", "400x400",
                            "--output", dir + "/big.png"},
                           dir);
    auto plain = lltest::run({lltest::bin("sweep-shininess-65"), "--backend", "reference", "--size", "200x200",
                              "--output", dir + "/plain.png"},
                             dir);
    ASSERT_EQ(big.exit_code, 0) << big.err;
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const ll::Image cell = lltest::load(dir + "/cells/cell-0-0.png"), b = lltest::load(dir + "/big.png");
    const ll::Image p = lltest::load(dir + "/plain.png");
    int differing = 0, smoothed = 0;
    for (int y = 0; y < 200; y++)
        for (int x = 0; x < 200; x++)
            for (int k = 0; k < 3; k++) {
                int sum = 0;
                for (int j = 0; j < 2; j++)
                    for (int i = 0; i < 2; i++) sum += b.rgb[((2 * y + j) * 400 + 2 * x + i) * 3 + k];
                const int c = cell.rgb[(y * 200 + x) * 3 + k];
                differing += c != (sum + 2) / 4;
                smoothed += c != p.rgb[(y * 200 + x) * 3 + k];
            }
    EXPECT_EQ(differing, 0) << "the cell is not the average of the 2x render";
    EXPECT_GT(smoothed, 0) << "supersampling changed nothing";
}

// shading=flat,gouraud,phong on Mesa: the phong cell is the program run
// with --shading phong there (lightlab's GLSL program), and, on llvmpipe,
// the reference's Phong cell pixel for pixel (tests/test_conformance.cpp's
// phong bounds: materials is bit-identical); the gouraud cell is not it.
TEST(Sweep, ShadingAxisOnMesa) {
    const std::string dir = lltest::fresh_dir("sweep-shading");
    std::map<std::string, ll::Image> phong_cell;
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        const std::string cells = dir + "/cells-" + backend;
        auto r = lltest::run({lltest::bin("lightlab-sweep"), "materials", "--cols", "shading=flat,gouraud,phong",
                              "--backend", backend, "--cell", "200x200", "--cells", cells, "--output",
                              dir + "/grid-" + backend + ".png"},
                             dir);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::string alone = dir + "/alone-" + backend + ".png";
        auto a = lltest::run({lltest::bin("materials"), "--backend", backend, "--size", "200x200", "--shading",
                              "phong", "--output", alone},
                             dir);
        ASSERT_EQ(a.exit_code, 0) << a.err;
        phong_cell[backend] = lltest::load(cells + "/cell-0-2.png");
        EXPECT_EQ(phong_cell[backend].rgb, lltest::load(alone).rgb) << "the phong cell is not --shading phong";
        EXPECT_NE(phong_cell[backend].rgb, lltest::load(cells + "/cell-0-1.png").rgb) << "phong is gouraud";
    }
    EXPECT_EQ(phong_cell[lltest::headless()].rgb, phong_cell["reference"].rgb);
    EXPECT_EQ(phong_cell["egl"].rgb, phong_cell["reference"].rgb);
}

TEST(Sweep, BadInputIsASentence) {
    const std::string dir = lltest::fresh_dir("sweep-bad");
    struct Bad {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Bad> cases = {
        {{"materials", "--rows", "GL_FRONT.GL_SHINY=5,10"},
         "--rows GL_FRONT.GL_SHINY=5: GL_FRONT has no parameter GL_SHINY (valid: GL_AMBIENT"},
        {{"materials", "--rows", "GL_FRONT.GL_SHININESS=5,200"},
         "--rows GL_FRONT.GL_SHININESS=200: GL_SHININESS (n_s) must be from 0 to 128"},
        {{"materials", "--rows", "shininess"}, "--rows shininess: not of the form NAME=V1,V2,..."},
        {{"no-such-program", "--rows", "GL_FRONT.GL_SHININESS=5"},
         "no-such-program: no such program beside lightlab-sweep (give its path"},
        {{"materials"}, "--rows NAME=V1,V2,... or --cols NAME=V1,V2,...: give at least one"},
    };
    for (const Bad &c : cases) {
        std::vector<std::string> argv = {lltest::bin("lightlab-sweep")};
        argv.insert(argv.end(), c.args.begin(), c.args.end());
        argv.insert(argv.end(), {"--output", dir + "/x.png"});
        auto r = lltest::run(argv, dir);
        EXPECT_EQ(r.exit_code, 2) << c.message;
        lltest::expect_one_line(r, "lightlab-sweep", c.message);
        EXPECT_TRUE(lltest::list_dir(dir).empty()) << "no partial image";
    }
}

}  // namespace
