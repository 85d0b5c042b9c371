#include "compare.h"

#include "base/errors.h"
#include "image.h"
#include "oiio_plugin.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace ll {

CompareReport compare_images(const Image &a, const Image &b, const std::string &name_a,
                             const std::string &name_b, int fail_lsb) {
    if (a.width != b.width || a.height != b.height)
        throw Error(kUsageError, "the images differ in size: " + name_a + " is " + std::to_string(a.width) + "x" +
                                     std::to_string(a.height) + ", " + name_b + " is " + std::to_string(b.width) +
                                     "x" + std::to_string(b.height));
    CompareReport r;
    r.pixels = static_cast<long long>(a.width) * a.height;
    if (a.rgb == b.rgb) {
        // The same bytes: nothing differs, so there is nothing to measure.
        r.identical = r.pixels;
        r.psnr = std::numeric_limits<double>::infinity();
        return r;
    }
    char why[1024] = "";
    if (!oiio("comparing " + name_a + " and " + name_b)
             .compare_rgb8(a.rgb.data(), b.rgb.data(), a.width, a.height, fail_lsb, &r, why, sizeof why))
        throw Error(kRuntimeFailure, "comparing " + name_a + " and " + name_b + ": " + why);
    return r;
}

Image error_image(const Image &a, const Image &b) {
    Image out;
    out.width = a.width;
    out.height = a.height;
    out.rgb.resize(a.rgb.size());
    const unsigned char green[3] = {0, 200, 0}, yellow[3] = {255, 220, 0}, red[3] = {255, 0, 0};
    for (size_t p = 0; p + 2 < a.rgb.size() && p + 2 < b.rgb.size(); p += 3) {
        int worst = 0;
        for (int c = 0; c < 3; c++) worst = std::max(worst, std::abs(a.rgb[p + c] - b.rgb[p + c]));
        const unsigned char *col = worst == 0 ? green : worst == 1 ? yellow : red;
        for (int c = 0; c < 3; c++) out.rgb[p + c] = col[c];
    }
    return out;
}

std::string format_report(const CompareReport &r) {
    char buf[1024];
    const double pct = r.pixels ? 100.0 * r.identical / r.pixels : 100.0;
    std::snprintf(buf, sizeof buf,
                  "pixels identical:    %lld of %lld (%.4f%%)\n"
                  "pixels off > 1 LSB:  %lld\n"
                  "largest error:       %d LSB at (%d,%d) channel %c\n"
                  "mean error:          %.3g\n"
                  "RMS error:           %.3g\n"
                  "PSNR:                %s dB\n",
                  r.identical, r.pixels, pct, r.beyond_one_lsb, r.max_error_lsb, r.max_x, r.max_y,
                  "RGB"[r.max_channel < 3 && r.max_channel >= 0 ? r.max_channel : 0], r.mean, r.rms,
                  std::isfinite(r.psnr) ? std::to_string(r.psnr).c_str() : "inf");
    return buf;
}

void write_error_image(const Image &a, const Image &b, const std::string &path) {
    write_image(error_image(a, b), path, "--diff");
    std::printf("error image:         %s\n", path.c_str());
}

bool within_thresholds(const CompareReport &r, int fail_lsb, double fail_percent) {
    const double allowed = fail_percent / 100.0 * static_cast<double>(r.pixels);
    if (static_cast<double>(r.beyond_fail) <= allowed) return true;
    std::printf("FAIL: %lld pixels off by more than %d LSB; at most %.0f allowed\n", r.beyond_fail, fail_lsb,
                allowed);
    return false;
}

}  // namespace ll
