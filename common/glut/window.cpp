// The window: glutCreateWindow picks and makes the backend, and the window
// calls a windowed backend carries out (freeglut's fg_window.c).
#include "glut_state.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "image/image.h"
#include "teach/parameters.h"
#include "teach/phong.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <unistd.h>

namespace ll {
namespace {

std::unique_ptr<Backend> make_backend(const std::string &name) {
    std::unique_ptr<Backend> b;
    if (name == "osmesa") b = make_osmesa_backend();
    if (name == "egl") b = make_egl_backend();
    if (name == "glfw") b = make_glfw_backend();
    if (name == "reference") b = make_reference_backend();
    if (!b) {
        const char *package = name == "osmesa" ? "libosmesa6-dev"
                              : name == "egl"  ? "libegl-dev"
                                               : "libglfw3-dev";
        throw Error(kRuntimeFailure, "--backend " + name +
                                         ": not built into this lightlab (install " + package +
                                         " and re-run cmake)");
    }
    return b;
}

std::string choose_backend() {
    if (!g.options.backend.empty()) return g.options.backend;
    if (display_reachable()) return "glfw";
    for (const std::string &b : built_backends())
        if (b != "glfw" && b != "reference") return b;  // osmesa before egl when both are built
    return "glfw";
}

// The window the program asked for, at --size when given (--aspect pad: a
// square of the smaller side, the image padded to --size).
WindowRequest window_request(const char *title) {
    WindowRequest r = g.request;
    r.title = title ? title : "";
    if (g.options.width > 0) {
        r.width = g.options.width;
        r.height = g.options.height;
        if (g.options.aspect == "pad" && r.width != r.height) {
            // The program gets a square window; the image is padded.
            g.pad_width = r.width;
            g.pad_height = r.height;
            r.width = r.height = std::min(g.pad_width, g.pad_height);
        }
    }
    return r;
}

// Where the frames go: offscreen <program>.png unless --output names a
// file; one animation for a .gif of several frames; --explain in a window,
// its first frame in a temporary file of lightlab's own.
void plan_output(const Backend &backend, const WindowRequest &r) {
    if (backend.offscreen() && g.options.output.empty()) {
        g.options.output = program_name() + ".png";
        check_output_path(g.options.output);
    }
    g.want_capture = !g.options.output.empty();
    // An animated GIF: every frame into one file (offscreen, more than one frame).
    g.animation = g.want_capture && backend.offscreen() && g.options.frames > 1 && !g.options.time &&
                  !has_frame_number(g.options.output) && image_extension(g.options.output) == "gif";
    if (g.pad_width > 0 && !g.options.quiet)
        std::fprintf(stderr, "%s: --aspect pad: rendered %dx%d, the program's square, and padded to %dx%d with "
                             "its clear colour\n",
                     program_name().c_str(), r.width, r.height, g.pad_width, g.pad_height);
    if (g.options.explain_x >= 0 && g.options.output.empty()) {
        char path[] = "/tmp/lightlab-explain-window-XXXXXX.png";
        const int fd = mkstemps(path, 4);
        if (fd < 0) throw Error(kRuntimeFailure, "--explain: cannot make a temporary file");
        close(fd);
        g.options.output = path;
        g.explain_temp_output = path;
    }
}

// --explain X,Y: a pixel of the window's framebuffer.
void check_explain_pixel() {
    if (g.options.explain_x < 0) return;
    int w = 0, h = 0;
    g.backend->size(&w, &h);
    if (g.options.explain_x >= w || g.options.explain_y >= h)
        throw Error(kUsageError, "--explain " + std::to_string(g.options.explain_x) + "," +
                                     std::to_string(g.options.explain_y) + ": outside the " + std::to_string(w) +
                                     "x" + std::to_string(h) + " image (x from 0 to " + std::to_string(w - 1) +
                                     ", y from 0 to " + std::to_string(h - 1) + ", the top row 0)");
}

// --info: the backend, GL's strings, the quirks the reference copies, the
// Phong path.
void print_info(const std::string &name, const std::string &reference_target) {
    auto str = [](GLenum e) {
        const GLubyte *s = gl.GetString(e);
        return s ? reinterpret_cast<const char *>(s) : "(null)";
    };
    const char *program = program_name().c_str();
    std::fprintf(stderr, "%s: backend: %s (%s)\n", program, g.backend->name(), g.backend->describe().c_str());
    std::fprintf(stderr, "%s: GL_VENDOR: %s\n", program, str(GL_VENDOR));
    std::fprintf(stderr, "%s: GL_RENDERER: %s\n", program, str(GL_RENDERER));
    std::fprintf(stderr, "%s: GL_VERSION: %s\n", program, str(GL_VERSION));
    if (name == "reference") {
        std::fprintf(stderr, "%s: quirks: %s (--reference %s)\n", program, reference_target.c_str(),
                     g.options.reference.c_str());
    } else {
        bool measured = false;
        const std::string set = quirk_set_for(str(GL_VERSION), &measured);
        std::fprintf(stderr, "%s: quirks: the reference copies %s for this Mesa%s\n", program, set.c_str(),
                     measured ? "" : " (not a measured release: the newest measured one's)");
    }
    if (g.options.shading == "phong")
        std::fprintf(stderr, "%s: --shading phong: %s\n", program,
                     name == "reference" ? "the reference's per-fragment light_vertex"
                                         : ("lightlab's GLSL program, GLSL " + phong_shading_language()).c_str());
}

}  // namespace
}  // namespace ll

using namespace ll;

extern "C" {

int glutCreateWindow(const char *title) {
    guarded([&] {
        require_init("glutCreateWindow");
        if (g.backend)
            throw Error(kRuntimeFailure, "glutCreateWindow: lightlab programs have one window");
        WindowRequest r = window_request(title);
        const std::string name = choose_backend();
        if (g.pad_width > 0 && name == "glfw")
            throw Error(kUsageError, "--aspect pad: for offscreen images (a window is the size its student makes "
                                     "it): use --backend osmesa, egl or reference");
        auto backend = make_backend(name);
        plan_output(*backend, r);
        std::string reference_target;  // --info's line: which Mesa's quirks the reference copies
        if (name == "reference") reference_target = resolve_reference_target(g.options.reference, g.options.quiet);
        r.options = &g.options;
        backend->create(r);
        g.backend = std::move(backend);
        // --shading phong off the reference: lightlab's GLSL program (phong_glsl.cpp).
        if (g.options.shading == "phong" && name != "reference") start_phong_shading(name);
        check_explain_pixel();
        record_given_values(!g.backend->offscreen());  // for the window's parameter panel
        apply_overrides();
        if (g.options.info) print_info(name, reference_target);
    });
    return 1;
}

// The window calls: a windowed backend carries them out at once; offscreen
// they change nothing (the image keeps its size).
static void change_window(const std::function<void(WindowChange &)> &set) {
    guarded([&] {
        require_window("a glut window call");
        WindowChange change;
        set(change);
        g.backend->change_window(change);
    });
}
void glutSetWindowTitle(const char *title) {
    change_window([&](WindowChange &c) { c.title = title ? title : "", c.set_title = true; });
}
void glutSetIconTitle(const char *) {}  // GLFW has no icon title; the window title stands
void glutReshapeWindow(int width, int height) {
    if (width <= 0 || height <= 0) return;  // freeglut ignores it too
    change_window([&](WindowChange &c) { c.width = width, c.height = height; });
}
void glutPositionWindow(int x, int y) {
    change_window([&](WindowChange &c) { c.move = true, c.x = x, c.y = y; });
}
void glutFullScreen(void) { change_window([](WindowChange &c) { c.fullscreen = 1; }); }
void glutLeaveFullScreen(void) { change_window([](WindowChange &c) { c.fullscreen = 0; }); }
void glutFullScreenToggle(void) {
    change_window([](WindowChange &c) { c.fullscreen = g.backend->fullscreen() ? 0 : 1; });
}
void glutShowWindow(void) { change_window([](WindowChange &c) { c.show = 0; }); }
void glutHideWindow(void) { change_window([](WindowChange &c) { c.show = 1; }); }
void glutIconifyWindow(void) { change_window([](WindowChange &c) { c.show = 2; }); }
void glutSetCursor(int cursor) {
    g.cursor = cursor;
    change_window([&](WindowChange &c) { c.cursor = cursor; });
}
void glutWarpPointer(int x, int y) {
    change_window([&](WindowChange &c) { c.warp = true, c.warp_x = x, c.warp_y = y; });
}
// One window: its number is 1.
int glutGetWindow(void) { return g.backend ? 1 : 0; }
void glutSetWindow(int) {}
void glutPostWindowRedisplay(int) { g.redisplay = true; }
void glutDestroyWindow(int) {
    // The one window goes: its close callback runs, then freeglut's close
    // action: the program ends (GLUT_ACTION_EXIT, and always offscreen), or
    // glutMainLoop returns to the program.
    guarded([] {
        require_window("glutDestroyWindow");
        if (g.callbacks.close) g.callbacks.close();
        if (g.close_action == GLUT_ACTION_EXIT || g.backend->offscreen() || !g.in_main_loop) leave(0);
        g.leave = true;
    });
}

}  // extern "C"
