// Comparing two images, for lightlab-diff, --compare and the tests. The
// metrics are OpenImageIO's (ImageBufAlgo::compare, through the plugin: see
// image.h); this adds the counts a conformance report needs and the
// dEQP-style error image.
#pragma once

#include <string>

namespace ll {

struct Image;

struct CompareReport {
    long long pixels = 0;          // width * height
    long long identical = 0;       // pixels whose RGB are all equal
    long long beyond_one_lsb = 0;  // pixels with some channel off by more than 1/255
    long long beyond_fail = 0;     // pixels with some channel off by more than `fail_lsb`
    int max_error_lsb = 0;         // the largest channel difference, in 1/255 steps
    int max_x = 0, max_y = 0, max_channel = 0;  // where (image coordinates, top row 0)
    double mean = 0, rms = 0, psnr = 0;         // OpenImageIO's, on values in [0,1]
};

// Throws ll::Error(2) when the sizes differ, naming both. Two images with
// the same bytes are reported identical without OpenImageIO (every metric
// is then zero and PSNR infinite); any other pair is measured by it.
CompareReport compare_images(const Image &a, const Image &b, const std::string &name_a,
                             const std::string &name_b, int fail_lsb = 0);

// Green where equal, yellow within 1 LSB, red beyond.
Image error_image(const Image &a, const Image &b);

// The report as lines of text, for a terminal.
std::string format_report(const CompareReport &r);

// Writes error_image(a, b) to `path` (through write_image: a temporary name,
// then renamed) and prints where it is. Throws Error.
void write_error_image(const Image &a, const Image &b, const std::string &path);

// --fail LSB / --fail-percent P: true when at most P% of the pixels are off
// by more than the report's fail_lsb; otherwise prints a FAIL line.
bool within_thresholds(const CompareReport &r, int fail_lsb, double fail_percent);

}  // namespace ll
