// lightlab-diff A B [--diff FILE] [--fail LSB] [--fail-percent P]
//
// Compares two images pixel by pixel (OpenImageIO's ImageBufAlgo::compare,
// through lightlab's plugin)
// and says how they agree. Exit 0 when at most P% of the pixels are off by
// more than LSB (defaults 0 and 0: the images must be identical), 1 when
// more are, 2 for usage errors (a missing file, images of different sizes),
// 3 when it cannot do the work here (OpenImageIO's plugin missing, an
// unwritable --diff):
// never 1, which would read as "the images differ".
#include "base/errors.h"
#include "base/options.h"
#include "image/compare.h"
#include "image/image.h"


#include <cstdio>
#include <cstdlib>
#include <string>


int main(int argc, char **argv) {
    ll::set_program_name(argv[0]);
    int status = 0;
    ll::guarded([&] {
        try {
            std::string files[2], diff_path;
            int nfiles = 0;
            int fail_lsb = 0;
            double fail_percent = 0;
            for (int i = 1; i < argc; i++) {
                std::string a = argv[i];
                auto value = [&]() -> const char * {
                    if (i + 1 >= argc) throw ll::Error(ll::kUsageError, a + ": missing its value");
                    return argv[++i];
                };
                if (a == "--help") {
                    std::printf("usage: lightlab-diff A B [--diff FILE] [--fail LSB] [--fail-percent P]\n"
                                "Compares two images; exit 0 if at most P%% of pixels are off by more "
                                "than LSB (default: identical), 1 if more, 2 for usage errors, 3 if it cannot\n"
                                "compare (OpenImageIO's plugin missing).\n");
                    std::exit(0);
                } else if (a == "--diff") {
                    diff_path = value();
                    ll::check_output_path(diff_path, "--diff");
                } else if (a == "--fail") {
                    fail_lsb = static_cast<int>(ll::parse_number(a, value(), 0, 255));
                } else if (a == "--fail-percent") {
                    fail_percent = ll::parse_number(a, value(), 0, 100);
                } else if (a.rfind("--", 0) == 0) {
                    throw ll::Error(ll::kUsageError, a + ": unknown option (see --help)");
                } else if (nfiles < 2) {
                    files[nfiles++] = a;
                } else {
                    throw ll::Error(ll::kUsageError, a + ": only two images can be compared");
                }
            }
            if (nfiles != 2) throw ll::Error(ll::kUsageError, "two images are needed (see --help)");
            const ll::Image a = ll::read_image(files[0]);
            const ll::Image b = ll::read_image(files[1]);
            auto r = ll::compare_images(a, b, files[0], files[1], fail_lsb);
            std::fputs(ll::format_report(r).c_str(), stdout);
            if (!diff_path.empty()) ll::write_error_image(a, b, diff_path);
            if (!ll::within_thresholds(r, fail_lsb, fail_percent)) status = 1;
        } catch (const ll::Error &e) {
            ll::die(e.code == ll::kRuntimeFailure ? 3 : e.code, e.what());
        }
    });
    return status;
}
