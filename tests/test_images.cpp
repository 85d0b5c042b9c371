// test_images: the image files lightlab writes, as a user gets them.
//  - A PNG run (the figures' path) never maps OpenImageIO: the dynamic
//    loader's own record of a real run (LD_DEBUG=files) lists no
//    libOpenImageIO and no plugin, on every offscreen backend.
//  - Every extension the unknown-extension sentence names really works:
//    written, read back at the right size, lossless formats pixel for pixel,
//    and two writes 1.5 s apart give the same bytes; two runs of the
//    program do too, for the common formats. SOURCE_DATE_EPOCH is the date
//    that TIFF stores.
//  - --compare and lightlab-diff measure differing images (through the
//    plugin) and report identical ones as such.
#include "support.h"

#include "../common/base/options.h"
#include "../common/image/image.h"

#include <gtest/gtest.h>

#include <set>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace {

const std::string kDemo = "spotlight";

using lltest::slurp;

// The libraries the loader opened for a run, from LD_DEBUG=files (which it
// prints on stderr, one "file=<name> [0];  needed by ..." or "... dynamically
// loaded by ..." line per library).
std::vector<std::string> loaded_libraries(const lltest::Result &r) {
    std::vector<std::string> libs;
    for (const std::string &line : lltest::lines(r.err)) {
        const size_t at = line.find("file=");
        if (at == std::string::npos) continue;
        const size_t end = line.find_first_of(" \t", at);
        libs.push_back(line.substr(at + 5, end == std::string::npos ? std::string::npos : end - at - 5));
    }
    return libs;
}

// stderr without LD_DEBUG's lines ("  1234:\t..."): what the program said.
std::string without_loader_lines(const std::string &err) {
    std::string out;
    for (const std::string &line : lltest::lines(err)) {
        size_t i = 0;
        while (i < line.size() && (line[i] == ' ' || (line[i] >= '0' && line[i] <= '9'))) i++;
        if (i < line.size() && line[i] == ':' && i > 0) continue;
        out += line + "\n";
    }
    return out;
}

bool any_contains(const std::vector<std::string> &libs, const std::string &part) {
    for (const auto &l : libs)
        if (l.find(part) != std::string::npos) return true;
    return false;
}

TEST(Images, APngRunDoesNotLoadOpenImageIO) {
    const std::string dir = lltest::fresh_dir("images/no-oiio");
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        auto r = lltest::run({lltest::bin(kDemo), "--backend", backend, "--output", dir + "/f.png"}, dir,
                             {{"LD_DEBUG", "files"}});
        ASSERT_EQ(r.exit_code, 0) << backend << ": " << without_loader_lines(r.err);
        const auto libs = loaded_libraries(r);
        // The record is real: the C library and, for Mesa, Mesa itself are in it.
        EXPECT_TRUE(any_contains(libs, "libc.so")) << backend << ": no LD_DEBUG record in:\n" << r.err.substr(0, 2000);
        if (backend == "osmesa") {
            EXPECT_TRUE(any_contains(libs, "libOSMesa")) << backend;
        }
        EXPECT_FALSE(any_contains(libs, "libOpenImageIO")) << backend << " --output f.png loaded OpenImageIO";
        EXPECT_FALSE(any_contains(libs, "liblightlab-oiio")) << backend << " --output f.png loaded the plugin";
    }
    // The same record shows the plugin where it is needed: a TIFF.
    auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--output", dir + "/f.tif"}, dir,
                         {{"LD_DEBUG", "files"}});
    ASSERT_EQ(r.exit_code, 0);
    const auto libs = loaded_libraries(r);
    EXPECT_TRUE(any_contains(libs, "liblightlab-oiio")) << "--output f.tif did not load the plugin";
    EXPECT_TRUE(any_contains(libs, "libOpenImageIO")) << "--output f.tif did not load OpenImageIO";
}

// The extensions of "(lightlab writes .png .avif ...)" in the unknown-extension sentence.
std::vector<std::string> advertised_extensions() {
    const std::string dir = lltest::fresh_dir("images/list");
    auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--output", dir + "/x.nosuch"}, dir);
    EXPECT_EQ(r.exit_code, 2);
    const std::string key = "(lightlab writes ";
    const size_t at = r.err.find(key), end = r.err.find(')', at);
    EXPECT_NE(at, std::string::npos) << r.err;
    std::vector<std::string> exts;
    if (at == std::string::npos || end == std::string::npos) return exts;
    std::stringstream s(r.err.substr(at + key.size(), end - at - key.size()));
    for (std::string e; s >> e;) exts.push_back(e.substr(1));  // without the dot
    return exts;
}

// Formats that keep 8-bit RGB exactly; the others (JPEG's family, WebP,
// HEIF/AVIF, GIF's palette, Radiance HDR's shared exponent) are lossy by
// design and are checked for size only.
bool lossless(const std::string &ext) {
    for (const char *e : {"jpg", "jpeg", "jpe", "jif", "jfif", "jfi", "webp", "heic", "heif", "heics", "hif", "avif", "gif",
                          "hdr", "rgbe"})
        if (ext == e) return false;
    return true;
}

TEST(Images, EveryAdvertisedExtensionWorks) {
    const auto exts = advertised_extensions();
    // The four the README names, at least, and PNG first.
    ASSERT_FALSE(exts.empty());
    EXPECT_EQ(exts[0], "png");
    for (const char *must : {"tif", "exr", "jpg", "bmp", "ppm", "webp"})
        EXPECT_NE(std::find(exts.begin(), exts.end(), must), exts.end()) << "." << must << " is not listed";
    const std::string dir = lltest::fresh_dir("images/formats");
    auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--size", "64x48", "--output", dir + "/r.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ll::Image png = lltest::load(dir + "/r.png");
    ASSERT_EQ(png.width, 64);
    // In this process, through the functions a program's --output goes
    // through (check_output_path, write_image: one plugin load for all 30-odd
    // formats instead of one a run), twice, a second and a half apart: a date
    // from the clock would differ. TwoRunsGiveTheSameBytes does the same
    // across processes for the common formats.
    unsetenv("SOURCE_DATE_EPOCH");
    const auto first_pass = std::chrono::steady_clock::now();
    std::set<std::string> broken;  // writers OpenImageIO advertises and that write nothing here
    for (const char *pass : {"a", "b"}) {
        if (std::string(pass) == "b") std::this_thread::sleep_until(first_pass + std::chrono::milliseconds(1500));
        for (const auto &e : exts) {
            const std::string file = dir + "/" + pass + "." + e;
            try {
                ll::check_output_path(file);
                ll::write_image(png, file);
            } catch (const std::exception &x) {
                // OpenImageIO 3.1's OpenJPH writer (.j2c, .jph) writes nothing
                // on Debian unstable (measured: "failed to open ... for
                // writing" through its file, an empty file otherwise): the
                // runtime must then say so in its sentence and leave no file.
                const std::string why = x.what();
                if ((e == "j2c" || e == "jph") &&
                    (why.find("ojph") != std::string::npos || why.find("empty file") != std::string::npos)) {
                    std::printf("known: .%s: OpenImageIO's OpenJPH writer wrote nothing here (%s)\n", e.c_str(),
                                why.c_str());
                    EXPECT_NE(access(file.c_str(), F_OK), 0) << file << " was left behind";
                    broken.insert(e);
                    continue;
                }
                ADD_FAILURE() << "." << e << ": " << why;
            }
        }
    }
    for (const auto &e : exts) {
        if (broken.count(e)) continue;
        SCOPED_TRACE("." + e);
        const ll::Image img = lltest::load(dir + "/a." + e);
        EXPECT_EQ(img.width, 64);
        EXPECT_EQ(img.height, 48);
        if (lossless(e)) {
            EXPECT_TRUE(img.rgb == png.rgb) << "." << e << " changed the pixels";
        }
        const std::string a = slurp(dir + "/a." + e), b = slurp(dir + "/b." + e);
        EXPECT_FALSE(a.empty());
        EXPECT_TRUE(a == b) << "two writes gave different ." << e << " files";
    }
    EXPECT_EQ(lltest::list_dir(dir).size(), 2 * (exts.size() - broken.size()) + 1) << "no temporary file may remain";
}

TEST(Images, TwoRunsGiveTheSameBytes) {
    const std::string dir = lltest::fresh_dir("images/runs");
    const std::vector<std::string> exts = {"png", "tif", "exr", "jpg", "bmp", "webp"};
    auto render = [&](const std::string &file) {
        auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--size", "64x48", "--output", file}, dir,
                             {{"SOURCE_DATE_EPOCH", "<unset>"}});
        EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
        EXPECT_TRUE(r.err.empty()) << file << ": " << r.err;
    };
    const auto first_pass = std::chrono::steady_clock::now();
    for (const auto &e : exts) render(dir + "/a." + e);
    std::this_thread::sleep_until(first_pass + std::chrono::milliseconds(1500));
    for (const auto &e : exts) render(dir + "/b." + e);
    for (const auto &e : exts) {
        const std::string a = slurp(dir + "/a." + e), b = slurp(dir + "/b." + e);
        EXPECT_FALSE(a.empty()) << e;
        EXPECT_TRUE(a == b) << "two runs wrote different ." << e << " files";
    }
    EXPECT_EQ(lltest::list_dir(dir).size(), 2 * exts.size()) << "no temporary file may remain";
}

// Formerly an 8-bit render was written as half-float EXR holding the codes
// /255, tagged linear. Now the EXR holds linear light, the sRGB curve
// decoded (oiiotool --dumpdata's value against the PNG's code, decoded here
// in double: half floats keep 11 bits, so 1e-3 relative), says Linear and
// what it came from, and reads back as the very 8-bit values; the TIFF
// keeps the 8-bit codes and says they are sRGB as displayed.
// FNV-1a, 64 bits: a file's bytes in one number.
unsigned long long fnv1a(const std::string &bytes) {
    unsigned long long h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

// The same image is the same bytes on every machine lightlab runs on
// (ci/matrix runs this on Debian 12, 13 and unstable: libpng 1.6 and zlib
// 1.2 to 1.3, OpenImageIO 2.4 to 3.1): a PNG, written by the runtime, and an
// animated GIF with its frame delays, written by OpenImageIO and set by
// lightlab (oiio_plugin.cpp's set_gif_delays). The images are the
// reference's, with Mesa 22.3's quirks named, so that the pixels are the same
// everywhere. The numbers were measured on those three machines; a change
// of these programs or of the reference's pixels changes them too.
TEST(Images, ThePngAndGifBytesAreTheSameOnEveryMachine) {
    const std::string dir = lltest::fresh_dir("images/every-machine");
    auto png = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--reference", "mesa-22.3", "--output",
                            dir + "/s.png"},
                           dir);
    ASSERT_EQ(png.exit_code, 0) << png.err;
    EXPECT_EQ(fnv1a(lltest::slurp(dir + "/s.png")), 0xc33a3fa95596d86eull) << "spotlight's PNG bytes";
    auto gif = lltest::run({lltest::bin("animated"), "--backend", "reference", "--reference", "mesa-22.3", "--frames",
                            "4", "--fps", "10", "--output", dir + "/a.gif"},
                           dir);
    ASSERT_EQ(gif.exit_code, 0) << gif.err;
    EXPECT_EQ(fnv1a(lltest::slurp(dir + "/a.gif")), 0x6793a2f28a2c6e3aull) << "the animated GIF's bytes";
}

TEST(Images, ExrAndTiffSayWhatTheyHold) {
    const std::string dir = lltest::fresh_dir("images/truth");
    for (const char *e : {"png", "exr", "tif"}) {
        auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--size", "32x32", "--output",
                              dir + "/t." + e},
                             dir);
        ASSERT_EQ(r.exit_code, 0) << e << ": " << r.err;
    }
    const ll::Image png = lltest::load(dir + "/t.png");
    EXPECT_TRUE(lltest::load(dir + "/t.exr").rgb == png.rgb) << "the EXR does not read back as the render";
    EXPECT_TRUE(lltest::load(dir + "/t.tif").rgb == png.rgb) << "the TIFF does not read back as the render";
    auto exr = lltest::run({"/usr/bin/oiiotool", "--info", "-v", "--dumpdata", dir + "/t.exr"}, dir);
    ASSERT_EQ(exr.exit_code, 0) << exr.err;
    EXPECT_NE(exr.out.find("half openexr"), std::string::npos) << exr.out.substr(0, 400);
    // "Linear", which OpenImageIO 3 names by its colour interop ID.
    EXPECT_TRUE(exr.out.find("oiio:ColorSpace: \"Linear\"") != std::string::npos ||
                exr.out.find("oiio:ColorSpace: \"lin_rec709_scene\"") != std::string::npos)
        << exr.out.substr(0, 400);
    EXPECT_NE(exr.out.find("decoded to linear light with the sRGB curve"), std::string::npos);
    int checked = 0;
    for (const std::string &line : lltest::lines(exr.out)) {
        int x = 0, y = 0;
        float v[3];
        if (std::sscanf(line.c_str(), " Pixel (%d, %d): %f %f %f", &x, &y, &v[0], &v[1], &v[2]) != 5) continue;
        int code[3];
        lltest::pixel(png, x, y, code);
        for (int k = 0; k < 3; k++) {
            const double c = code[k] / 255.0;
            const double linear = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
            EXPECT_NEAR(v[k], linear, 1e-3 * linear + 1e-6) << "(" << x << "," << y << ") channel " << k;
        }
        checked++;
    }
    EXPECT_EQ(checked, 32 * 32) << "oiiotool --dumpdata gave no pixels";
    auto tif = lltest::run({"/usr/bin/oiiotool", "--info", "-v", dir + "/t.tif"}, dir);
    ASSERT_EQ(tif.exit_code, 0) << tif.err;
    EXPECT_NE(tif.out.find("uint8 tiff"), std::string::npos) << tif.out;
    EXPECT_NE(tif.out.find("an 8-bit framebuffer, sRGB as displayed"), std::string::npos) << tif.out;
}

TEST(Images, TiffStoresSourceDateEpoch) {
    const std::string dir = lltest::fresh_dir("images/date");
    for (auto [epoch, date] : std::vector<std::pair<std::string, std::string>>{
             {"1700000000", "2023:11:14 22:13:20"}, {"<unset>", "1970:01:01 00:00:00"}}) {
        const std::string f = dir + "/d.tif";
        auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--size", "16x16", "--output", f}, dir,
                             {{"SOURCE_DATE_EPOCH", epoch}});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        // TIFF's DateTime tag is ASCII, "YYYY:MM:DD HH:MM:SS".
        EXPECT_NE(slurp(f).find(date), std::string::npos) << "SOURCE_DATE_EPOCH=" << epoch << ": no " << date;
    }
}

TEST(Images, CompareAndDiffMeasureDifferences) {
    const std::string dir = lltest::fresh_dir("images/compare");
    // llvmpipe and the reference agree bit for bit (the conformance tests),
    // softpipe differs from both on a few pixels of this demo by 1 LSB.
    auto r = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--compare", lltest::headless(), "--output",
                          dir + "/c.png"},
                         dir, {{"GALLIUM_DRIVER", "softpipe"}, {"LD_DEBUG", "files"}});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("compare: reference"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("pixels identical:    810000 of 810000"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("largest error:       1 LSB"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FAIL:"), std::string::npos) << r.out;
    EXPECT_TRUE(any_contains(loaded_libraries(r), "libOpenImageIO")) << "the metrics are OpenImageIO's";

    // lightlab-diff: identical, different within --fail, different beyond, and a TIFF against a PNG.
    const std::string ref = dir + "/c.png", soft = dir + "/c." + lltest::headless() + ".png";
    auto same = lltest::run({lltest::bin("lightlab-diff"), ref, ref});
    EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
    EXPECT_NE(same.out.find("pixels identical:    810000 of 810000"), std::string::npos) << same.out;
    auto differ = lltest::run({lltest::bin("lightlab-diff"), ref, soft, "--diff", dir + "/e.png"});
    EXPECT_EQ(differ.exit_code, 1) << differ.out << differ.err;
    EXPECT_NE(differ.out.find("PSNR:"), std::string::npos) << differ.out;
    const ll::Image e = lltest::load(dir + "/e.png");
    EXPECT_EQ(e.width, 900);
    auto within = lltest::run({lltest::bin("lightlab-diff"), ref, soft, "--fail", "1"});
    EXPECT_EQ(within.exit_code, 0) << within.out << within.err;
    auto tif = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--output", dir + "/c.tif"});
    ASSERT_EQ(tif.exit_code, 0) << tif.err;
    auto cross = lltest::run({lltest::bin("lightlab-diff"), ref, dir + "/c.tif"});
    EXPECT_EQ(cross.exit_code, 0) << cross.out << cross.err;
}

}  // namespace
