// lightlab-figures with lists of its own (--list), as an instructor's
// project would have: every mistake in a list is one sentence naming its
// line, with exit 2 and nothing written; a pixel diagram whose pixel shows
// no lit surface says so and leaves nothing behind; a diagram drawn from a
// pixel, a schematic one and a profile come out as PNG, SVG and PDF, listed
// in the manifest with their kinds, and their hidden work files are gone.
#include "json.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

namespace {

// (Folders under test-output/lightlab-figures/: docs.contact-sheet empties
// test-output/figures/ as it starts, and may run at the same time.)
struct FiguresRun {
    lltest::Result result;
    std::string out;  // the --out folder
};

FiguresRun figures(const std::string &dir, const std::string &list_text) {
    std::ofstream(dir + "/list.txt") << list_text;
    std::ofstream(dir + "/programs.txt") << "";  // no registered programs: the list's figures alone
    FiguresRun r{{}, dir + "/out"};
    r.result = lltest::run({lltest::bin("lightlab-figures"), "--list", dir + "/list.txt", "--programs",
                            dir + "/programs.txt", "--out", r.out},
                           dir);
    return r;
}

TEST(Figures, EveryMistakeInAListIsOneSentenceNamingItsLine) {
    const std::string dir = lltest::fresh_dir("lightlab-figures/bad-lists");
    const std::string head = "[f]\nslide = S\nshows = W\n";
    const struct {
        std::string list, message;
    } cases[] = {
        {head + "colour = red\n", "list.txt:4: unknown key 'colour'"},
        {head + "diagram = teapot\n", "list.txt:1: [f]: no diagram 'teapot' (valid: "},
        {head + "diagram = phong-vectors\nprogram = materials\n",
         "diagram phong-vectors is drawn from a pixel of a program: needs program and pixel"},
        {head + "diagram = refraction\nprogram = materials\n", "diagram refraction is schematic: no program nor pixel"},
        {head + "diagram = phong-vectors\nprogram = materials\npixel = 450\n", "list.txt:6: pixel = X,Y"},
        {head + "diagram = phong-vectors\nprogram = materials\npixel = -1,4\n", "list.txt:6: pixel = X,Y"},
        {head + "plot = fresnel\nprogram = materials\n", "a plot is drawn by lightlab-figures itself: no program"},
        {head + "plot = fresnel\ndiagram = refraction\n", "a plot or a diagram, not both"},
        {head + "program = materials\ncols = GL_FRONT.GL_SHININESS=5,10\nprofile = 10\n",
         "profile and shading are for a program's figure"},
        {head + "program = materials\nprofile = many\n", "list.txt:5: profile = a row of the image"},
        {head + "program = materials\nshading = toon\n", "list.txt:5: shading = gouraud or phong, not 'toon'"},
        {head + "program = materials\npixel = 3,4\n", "pixel is for a diagram drawn from a pixel"},
        {head + "plot = fresnel\nvalues = 1.5\n", "each curve is n,κ"},
        {"[f]\nshows = W\ndiagram = refraction\n", "list.txt:1: [f]: needs slide and shows"},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(c.list);
        const FiguresRun r = figures(dir, c.list);
        EXPECT_EQ(r.result.exit_code, 2);
        lltest::expect_one_line(r.result, "lightlab-figures", c.message);
        std::vector<std::string> left = lltest::list_dir(r.out);
        left.erase(std::remove(left.begin(), left.end(), "manifest.json"), left.end());
        EXPECT_TRUE(left.empty()) << "a bad list wrote " << left.size() << " files, the first " << left[0];
        lltest::run({"/bin/rm", "-rf", r.out}, dir);
    }
}

TEST(Figures, APixelWithNoLitSurfaceSaysSoAndLeavesNothing) {
    const std::string dir = lltest::fresh_dir("lightlab-figures/background-pixel");
    const FiguresRun r = figures(dir, "[v]\nslide = S\nshows = W\nprogram = materials\ndiagram = phong-vectors\n"
                               "pixel = 5,5\n");
    EXPECT_EQ(r.result.exit_code, 2);
    lltest::expect_one_line(r.result, "lightlab-figures",
                            "figure v: pixel (5, 5) of materials has no lit triangle (pick a pixel on a lit surface)");
    EXPECT_TRUE(lltest::list_dir(r.out).empty()) << "left behind: " << lltest::list_dir(r.out)[0];
}

TEST(Figures, DiagramsAndProfilesAreDrawnInThreeFormats) {
    const std::string dir = lltest::fresh_dir("lightlab-figures/drawn");
    const FiguresRun r = figures(dir,
                          "[cone]\nslide = Holofotes\nshows = o cone\nprogram = spotlight\n"
                          "diagram = spotlight-cone\npixel = 250,450\n\n"
                          "[snell]\nslide = Refração\nshows = Snell\ndiagram = refraction\n\n"
                          "[bands]\nslide = Mach\nshows = a linha\nprogram = mach-bands\nsize = 300x300\n"
                          "profile = 150\n");
    ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
    for (const std::string name : {"cone", "snell", "bands"}) {
        SCOPED_TRACE(name);
        const ll::Image png = lltest::load(r.out + "/" + name + ".png");
        EXPECT_GT(png.width, 0);
        EXPECT_NE(lltest::slurp(r.out + "/" + name + ".svg").find("<svg"), std::string::npos);
        EXPECT_EQ(lltest::slurp(r.out + "/" + name + ".pdf").rfind("%PDF-", 0), 0u);
    }
    for (const std::string &f : lltest::list_dir(r.out)) EXPECT_NE(f[0], '.') << "a work file stayed: " << f;
    const lltest::Json m = lltest::parse_json(lltest::slurp(r.out + "/manifest.json"));
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0]["kind"].string, "diagram");
    EXPECT_EQ(m[1]["kind"].string, "diagram");
    EXPECT_EQ(m[2]["kind"].string, "program");
    for (size_t i = 0; i < 3; i++) EXPECT_EQ(m[i]["vector"].size(), 2u);
    // The profile's figure: the render above, as wide as the plot (630 of
    // 900 points), and the plot under it: taller than the page is wide.
    const ll::Image bands = lltest::load(r.out + "/bands.png");
    EXPECT_EQ(bands.width, 900);
    EXPECT_GT(bands.height, 900);
}

// --size, --cell and --format: a program's render at --size, a sweep's
// cells at --cell (the grid's cells as wide), a plot as PNG and SVG only
// under --format svg, the manifest's vector files and each figure's
// command saying so; bad values are one sentence.
TEST(Figures, SizeCellAndFormatOptions) {
    const std::string dir = lltest::fresh_dir("lightlab-figures/options");
    std::ofstream(dir + "/list.txt") << "[render]\nslide = S\nshows = W\nprogram = materials\n\n"
                                        "[grid]\nslide = S\nshows = W\nprogram = materials\n"
                                        "cols = GL_FRONT.GL_SHININESS=5,65\n\n"
                                        "[curves]\nslide = S\nshows = W\nplot = cos-ns\n";
    std::ofstream(dir + "/programs.txt") << "";
    const std::vector<std::string> base = {lltest::bin("lightlab-figures"), "--list", dir + "/list.txt",
                                           "--programs", dir + "/programs.txt", "--out", dir + "/out"};
    std::vector<std::string> argv = base;
    argv.insert(argv.end(), {"--size", "200x150", "--cell", "120x100", "--format", "svg"});
    auto r = lltest::run(argv, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ll::Image render = lltest::load(dir + "/out/render.png");
    EXPECT_EQ(render.width, 200);
    EXPECT_EQ(render.height, 150);
    const ll::Image grid = lltest::load(dir + "/out/grid.png");
    EXPECT_GE(grid.width, 2 * 120);
    EXPECT_LT(grid.width, 2 * 120 + 200) << "the cells are not 120 wide";
    EXPECT_FALSE(lltest::slurp(dir + "/out/curves.svg").empty());
    EXPECT_TRUE(lltest::slurp(dir + "/out/curves.pdf").empty()) << "--format svg wrote a PDF";
    const lltest::Json m = lltest::parse_json(lltest::slurp(dir + "/out/manifest.json"));
    ASSERT_EQ(m.size(), 3u);
    ASSERT_EQ(m[2]["vector"].size(), 1u);
    EXPECT_EQ(m[2]["vector"][0].string, "curves.svg");
    EXPECT_NE(m[0]["command"].string.find("--size 200x150 --cell 120x100 --format svg"), std::string::npos)
        << m[0]["command"].string;
    EXPECT_NE(m[0]["renders"].string.find("--size 200x150"), std::string::npos) << m[0]["renders"].string;
    for (const auto &bad : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"--format", "tiff"}, "--format tiff: png, svg, pdf or all"},
             {{"--size", "0x5"}, "--size 0x5: not WxH with sizes from 1 to 16384"},
             {{"--cell", "big"}, "--cell big: not WxH"}}) {
        std::vector<std::string> a = base;
        a.insert(a.end(), bad.first.begin(), bad.first.end());
        auto b = lltest::run(a, dir);
        EXPECT_EQ(b.exit_code, 2);
        lltest::expect_one_line(b, "lightlab-figures", bad.second);
    }
}

}  // namespace
