// glutInit and the glutInit* calls before the window (freeglut's fg_init.c):
// lightlab's options come out of argv here.
#include "glut_state.h"
#include "base/errors.h"
#include "image/image.h"
#include "menu.h"
#include "teach/parameters.h"

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

using namespace ll;

extern "C" {

void glutInit(int *argcp, char **argv) {
    guarded([&] {
        g.options = parse_options(argcp, argv, built_backends());
        set_quiet(g.options.quiet);
        g.callbacks.menus = {menu_attached, menu_view, menu_in_use, menu_choose, bitmap_font_descent};
        std::vector<Setting> settings;
        for (const std::string &text : g.options.sets)
            for (const Setting &s : parse_setting(text)) settings.push_back(s);
        set_overrides(settings);
        if (!g.options.output.empty()) check_output_path(frame_file(g.options.output, 0));
        if (!g.options.diff_path.empty()) check_output_path(g.options.diff_path, "--diff");
        if (!g.initialised) std::atexit(at_exit);
        g.initialised = true;
        g.start = std::chrono::steady_clock::now();
    });
}

void glutInitDisplayMode(unsigned int mode) { g.request.mode = mode; }

void glutInitWindowSize(int width, int height) {
    if (width > 0 && height > 0) {
        g.request.width = width;
        g.request.height = height;
    }
}

void glutInitWindowPosition(int x, int y) {
    g.request.x = x;
    g.request.y = y;
}

}  // extern "C"
