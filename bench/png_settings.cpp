// bench-png-settings --lightlab: prints lightlab's level and filter.
// bench-png-settings FILE.png...: how long libpng takes to encode the given
// images, and how large they get, for zlib levels and PNG row filters. The
// measurement behind kPngSettings (common/image/png.cpp); ci/bench runs it on the
// lecture's figures. Times are the median of 5 passes over all the images.
#include "../common/image/image.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

int main(int argc, char **argv) {
    if (argc == 2 && std::string(argv[1]) == "--lightlab") {
        // lightlab's settings, for bench-floor: "LEVEL FILTER".
        const char *filter = ll::kPngSettings.filters == PNG_FILTER_NONE    ? "none"
                             : ll::kPngSettings.filters == PNG_FILTER_SUB   ? "sub"
                             : ll::kPngSettings.filters == PNG_FILTER_UP    ? "up"
                             : ll::kPngSettings.filters == PNG_FILTER_AVG   ? "avg"
                             : ll::kPngSettings.filters == PNG_FILTER_PAETH ? "paeth"
                                                                            : "several";
        std::printf("%d %s\n", ll::kPngSettings.level, filter);
        return 0;
    }
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench-png-settings FILE.png...\n");
        return 2;
    }
    std::vector<ll::Image> images;
    long long pixels = 0;
    for (int i = 1; i < argc; i++) {
        ll::Image img;
        const std::string why = ll::read_png(argv[i], &img);
        if (!why.empty()) {
            std::fprintf(stderr, "bench-png-settings: %s: %s\n", argv[i], why.c_str());
            return 1;
        }
        pixels += static_cast<long long>(img.width) * img.height;
        images.push_back(std::move(img));
    }
    char path[] = "/tmp/bench-png-XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0) return 1;
    unlink(path);

    struct Filter { const char *name; int mask; };
    const Filter filters[] = {{"none", PNG_FILTER_NONE}, {"sub", PNG_FILTER_SUB}, {"up", PNG_FILTER_UP},
                              {"paeth", PNG_FILTER_PAETH}, {"adaptive", PNG_ALL_FILTERS}};
    struct Strategy { const char *name; int value; };
    const Strategy strategies[] = {{"default", Z_DEFAULT_STRATEGY}, {"rle", Z_RLE}};
    std::printf("%zu images, %.1f Mpixels; ms to encode them all (median of 5), bytes in all\n", images.size(),
                pixels / 1e6);
    std::printf("%-6s %-9s %-8s %10s %12s\n", "level", "filter", "strategy", "ms", "bytes");
    for (int level : {1, 2, 3, 6, 9})
        for (const Filter &f : filters)
            for (const Strategy &s : strategies) {
                if (s.value == Z_RLE && level != 1) continue;  // RLE ignores the level
                const ll::PngSettings settings = {level, f.mask, s.value};
                std::vector<double> ms;
                off_t bytes = 0;
                for (int pass = 0; pass < 5; pass++) {
                    bytes = 0;
                    const auto t0 = std::chrono::steady_clock::now();
                    for (const ll::Image &img : images) {
                        if (ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) != 0) return 1;
                        const std::string why = ll::write_png(img, fd, settings);
                        if (!why.empty()) {
                            std::fprintf(stderr, "bench-png-settings: %s\n", why.c_str());
                            return 1;
                        }
                        struct stat st {};
                        fstat(fd, &st);
                        bytes += st.st_size;
                    }
                    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                }
                std::sort(ms.begin(), ms.end());
                const bool chosen = level == ll::kPngSettings.level && f.mask == ll::kPngSettings.filters &&
                                    s.value == ll::kPngSettings.strategy;
                std::printf("%-6d %-9s %-8s %10.1f %12lld%s\n", level, f.name, s.name, ms[2],
                            static_cast<long long>(bytes), chosen ? "   <- lightlab's" : "");
            }
    close(fd);
    return 0;
}
