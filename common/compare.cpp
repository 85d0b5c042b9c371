#include "compare.h"

#include "runtime.h"

#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ll {

OIIO::ImageBuf read_rgb8(const std::string &path) {
    OIIO::ImageBuf in(path);
    if (!in.read(0, 0, true, OIIO::TypeDesc::UINT8))
        throw Error(kUsageError, path + ": cannot read it as an image (" + in.geterror() + ")");
    if (in.nchannels() < 3)
        throw Error(kUsageError, path + ": has " + std::to_string(in.nchannels()) +
                                     " channel(s); lightlab compares RGB images");
    if (in.nchannels() == 3) return in;
    return OIIO::ImageBufAlgo::channels(in, 3, {0, 1, 2});
}

CompareReport compare_images(const OIIO::ImageBuf &a, const OIIO::ImageBuf &b,
                             const std::string &name_a, const std::string &name_b, int fail_lsb) {
    const auto &sa = a.spec(), &sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height)
        throw Error(kUsageError, "the images differ in size: " + name_a + " is " +
                                     std::to_string(sa.width) + "x" + std::to_string(sa.height) +
                                     ", " + name_b + " is " + std::to_string(sb.width) + "x" +
                                     std::to_string(sb.height));
    CompareReport r;
    r.pixels = static_cast<long long>(sa.width) * sa.height;
    // OpenImageIO counts, per pixel, "warn" (some channel > warnthresh) and
    // "fail" (some channel > failthresh); half an LSB separates the steps.
    const double lsb = 1.0 / 255.0;
    auto differ = OIIO::ImageBufAlgo::compare(a, b, /*failthresh=*/1.5 * lsb, /*warnthresh=*/0.5 * lsb);
    r.identical = r.pixels - static_cast<long long>(differ.nwarn);
    r.beyond_one_lsb = static_cast<long long>(differ.nfail);
    auto custom = OIIO::ImageBufAlgo::compare(a, b, (fail_lsb + 0.5) * lsb, 0.5 * lsb);
    r.beyond_fail = static_cast<long long>(custom.nfail);
    r.max_error_lsb = static_cast<int>(std::lround(differ.maxerror / lsb));
    r.max_x = differ.maxx;
    r.max_y = differ.maxy;
    r.max_channel = differ.maxc;
    r.mean = differ.meanerror;
    r.rms = differ.rms_error;
    r.psnr = differ.PSNR;
    return r;
}

OIIO::ImageBuf error_image(const OIIO::ImageBuf &a, const OIIO::ImageBuf &b) {
    const auto &s = a.spec();
    OIIO::ImageBuf out(OIIO::ImageSpec(s.width, s.height, 3, OIIO::TypeDesc::UINT8));
    std::vector<unsigned char> pa(static_cast<size_t>(s.width) * s.height * 3), pb(pa.size()), po(pa.size());
    a.get_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, pa.data());
    b.get_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, pb.data());
    for (size_t p = 0; p < pa.size(); p += 3) {
        int worst = 0;
        for (int c = 0; c < 3; c++) worst = std::max(worst, std::abs(pa[p + c] - pb[p + c]));
        const unsigned char green[3] = {0, 200, 0}, yellow[3] = {255, 220, 0}, red[3] = {255, 0, 0};
        const unsigned char *col = worst == 0 ? green : worst == 1 ? yellow : red;
        for (int c = 0; c < 3; c++) po[p + c] = col[c];
    }
    out.set_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, po.data());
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

void write_error_image(const OIIO::ImageBuf &a, const OIIO::ImageBuf &b, const std::string &path) {
    const OIIO::ImageBuf e = error_image(a, b);
    Image img;
    img.width = e.spec().width;
    img.height = e.spec().height;
    img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
    e.get_pixels(e.roi(), OIIO::TypeDesc::UINT8, img.rgb.data());
    write_image(img, path);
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
