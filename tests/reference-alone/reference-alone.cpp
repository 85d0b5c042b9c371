// reference-alone OUT.ppm: the reference GL as a library, with no runtime
// around it (no GLUT, no Mesa, no OpenImageIO, no libpng): a host of its own
// makes a context with a Config (reference/config.h), fills a GL table with
// the reference's commands (reference/api.h), draws scene.inc through it and
// writes the framebuffer as a binary PPM by hand; it prints the quirk set
// it drew with ("mesa-26.2"). ctest reference.alone
// checks its pixels against the whole build's (lit-sphere.c on
// --backend reference), and that a command the reference lacks reaches the
// host's failure hook with its sentence.
#include "api.h"
#include "context.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

namespace {

ll::GlTable table;

#define GL(name) table.name
#include "scene.inc"
#undef GL

struct Refused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: reference-alone OUT.ppm\n");
        return 2;
    }
    ll::ref::Config config;  // the newest measured Mesa's quirks (quirks.h), Gouraud, no --explain
    config.fail = [](const std::string &sentence) { throw Refused(sentence); };
    ll::ref::Context ctx(160, 120, true, false, config);
    ll::ref::make_current(&ctx);
    ll::ref::fill_table(table);
    scene();
    table.Finish();

    // A command the reference lacks: its sentence reaches the hook.
    try {
        table.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        std::fprintf(stderr, "reference-alone: glTexImage2D returned: the failure hook was not called\n");
        return 1;
    } catch (const Refused &e) {
        const std::string want = "glTexImage2D: not implemented by the reference backend";
        if (std::string(e.what()).compare(0, want.size(), want) != 0) {
            std::fprintf(stderr, "reference-alone: the hook got \"%s\", not \"%s...\"\n", e.what(), want.c_str());
            return 1;
        }
    }

    // The comparison means something only if the scene drew: the lit
    // sphere has hundreds of shades (measured: 1268), the clear colour one.
    std::set<uint32_t> shades;
    for (size_t i = 0; i < ctx.color.size(); i += 4)
        shades.insert(ctx.color[i] | ctx.color[i + 1] << 8 | ctx.color[i + 2] << 16);
    if (shades.size() < 200) {
        std::fprintf(stderr, "reference-alone: the scene drew %zu shades, not a lit sphere's hundreds\n", shades.size());
        return 1;
    }

    // The framebuffer's rows are top-down (context.h), as PPM's.
    FILE *f = std::fopen(argv[1], "wb");
    if (!f) {
        std::fprintf(stderr, "reference-alone: %s: cannot write it\n", argv[1]);
        return 1;
    }
    std::fprintf(f, "P6\n%d %d\n255\n", ctx.width, ctx.height);
    for (size_t i = 0; i < ctx.color.size(); i += 4) std::fwrite(&ctx.color[i], 1, 3, f);
    if (std::fclose(f) != 0) {
        std::fprintf(stderr, "reference-alone: %s: the write failed\n", argv[1]);
        return 1;
    }
    // The quirk set it drew with, for the whole build to draw with too.
    std::printf("mesa-%s\n", ctx.config.target.mesa.text().c_str());
    return 0;
}
