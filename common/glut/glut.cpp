// GLUT as the lecture's programs use it, on top of lightlab's backends.
//
// Offscreen (osmesa, egl) glutMainLoop runs one frame: reshape (or GLUT's
// default glViewport), display, then writes the image and exits 0. In a
// window (glfw) it is GLUT's usual loop; with --output the first frame is
// saved and the program exits.
#include "backends/backend.h"
#include "base/errors.h"
#include "base/process.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_errors.h"
#include "geometry.h"
#include "glut_state.h"
#include "menu.h"
#include "image/compare.h"
#include "image/image.h"
#include "base/options.h"
#include "teach/explain.h"
#include "teach/panel.h"
#include "teach/parameters.h"
#include "teach/phong.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>


namespace ll {
namespace {

struct Timer {
    std::chrono::steady_clock::time_point due;  // in a window
    long long due_ms;                           // offscreen, in virtual milliseconds
    void (*func)(int);
    int value;
};

struct Glut {
    bool initialised = false;
    Options options;
    WindowRequest request;
    std::unique_ptr<Backend> backend;
    Callbacks callbacks;
    bool redisplay = true;
    bool leave = false;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::vector<Timer> timers;
    // The frame to save: taken in glutSwapBuffers (before the swap) or, for a
    // single-buffered program that never swaps, after display returns, and
    // written at once: the program may end itself right after its swap.
    bool want_capture = false;
    int pad_width = 0, pad_height = 0;  // --aspect pad: the image's size (the window is square)
    bool captured = false;
    bool written = false;
    bool in_main_loop = false;
    Image frame;
    int close_action = GLUT_ACTION_EXIT;  // glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE)
    bool stroke_join_dots = false;        // glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS)
    int swaps = 0;                        // glutSwapBuffers calls so far
    // Offscreen the clock is virtual: GLUT_ELAPSED_TIME is this, which
    // advances only by frames (--frames, --fps) and timers.
    long long virtual_ms = 0;
    int frame_index = 0;  // the frame --output's frame number names
    std::string explain_temp_output;  // --explain in a window: where its first frame went
    // --frames N with a .gif --output: the frames, kept for one animation.
    bool animation = false;
    std::vector<Image> frames;
    int cursor = GLUT_CURSOR_INHERIT;
};

// Never destroyed: a program may end with exit() anywhere (in a callback,
// between glBegin and glEnd), and by the time static destructors would run,
// Mesa's own exit handlers have already torn down what a backend's
// destructor would touch (destroying the context then crashed OSMesa and
// hung EGL). The process's end releases it all.
Glut &g = *new Glut;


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

// --aspect pad: the square frame in the middle of a width x height image,
// the rest the frame's clear colour (as GL converts it: the nearest 8-bit
// value).
Image padded(const Image &square, int width, int height) {
    GLfloat clear[4] = {0, 0, 0, 0};
    gl.GetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    gl.GetError();
    Image out;
    out.width = width;
    out.height = height;
    out.rgb.resize(static_cast<size_t>(width) * height * 3);
    for (size_t i = 0; i < out.rgb.size(); i++) {
        const float c = std::fmin(std::fmax(clear[i % 3], 0.0f), 1.0f);
        out.rgb[i] = static_cast<unsigned char>(std::lround(c * 255.0f));
    }
    const int x0 = (width - square.width) / 2, y0 = (height - square.height) / 2;
    for (int y = 0; y < square.height; y++)
        std::copy_n(&square.rgb[static_cast<size_t>(y) * square.width * 3], static_cast<size_t>(square.width) * 3,
                    &out.rgb[(static_cast<size_t>(y + y0) * width + x0) * 3]);
    return out;
}

void capture_frame(const char *where) {
    if (!g.want_capture || g.captured) return;
    if (inside_begin_end()) {
        // GL cannot read the frame back there (§2.6.3): lightlab ends the
        // primitive, which then draws, and says so.
        warning(std::string(where) + ": reached between glBegin and glEnd (a glEnd is missing?): lightlab called "
                "glEnd to read the frame back, so the image shows the open primitive, which freeglut's window "
                "would not");
        end_open_primitive();
        gl.GetError();
    }
    int w = 0, h = 0;
    g.backend->size(&w, &h);
    g.frame = read_framebuffer(w, h);
    if (g.pad_width > 0) g.frame = padded(g.frame, g.pad_width, g.pad_height);
    g.captured = true;
    if (g.animation) return;  // run_offscreen keeps it, and writes them all at the end
    write_image(g.frame, frame_file(g.options.output, g.frame_index));
    g.written = true;
}

// The frame is in its file (taken now if the program never swapped); true
// when the program should exit.
bool finish_frame() {
    if (!g.want_capture) return false;
    capture_frame("the end of the display callback");
    return true;
}

// Runs at exit(): when the program ended itself inside the main loop before
// its frame was complete, the image it was asked for cannot exist. Say so,
// and make the exit status say so too.
void at_exit() {
    if (exiting_by_lightlab() || !g.in_main_loop || !g.want_capture || g.written) return;
    std::fflush(stdout);
    if (g.animation) {
        std::fprintf(stderr, "%s: --output %s: not written: the program called exit() at frame %d of the %d "
                             "the animation has\n",
                     program_name().c_str(), g.options.output.c_str(), g.frame_index, g.options.frames);
        std::fflush(stderr);
        _exit(kRuntimeFailure);
    }
    std::fprintf(stderr,
                 "%s: --output %s: not written: the program called exit() before its first frame was "
                 "complete (at glutSwapBuffers, or at the end of the display callback when GLUT_SINGLE)\n",
                 program_name().c_str(), g.options.output.c_str());
    std::fflush(stderr);
    _exit(kRuntimeFailure);
}

// --compare BACKEND: the same program, run again on BACKEND at the same
// size, writes <output stem>.<BACKEND>.png; then the two are compared.
// Returns the exit status: 0 within the thresholds, 1 beyond.
int run_compare() {
    const Options &o = g.options;
    const std::string &out = o.output;
    const size_t dot = out.rfind('.');
    const std::string other = out.substr(0, dot) + "." + o.compare_backend + out.substr(dot);
    int w = 0, h = 0;
    g.backend->size(&w, &h);
    if (run_and_wait("/proc/self/exe", rerun_arguments(o, o.compare_backend, other, w, h)) != 0)
        throw Error(kRuntimeFailure, "--compare " + o.compare_backend + ": the run on " + o.compare_backend +
                                         " failed (its message is above)");
    const Image a = read_image(out), b = read_image(other);
    CompareReport r = compare_images(a, b, out, other, o.fail_lsb);
    std::printf("compare: %s (%s) vs %s (%s)\n%s", g.backend->name(), out.c_str(), o.compare_backend.c_str(),
                other.c_str(), format_report(r).c_str());
    if (!o.diff_path.empty()) write_error_image(a, b, o.diff_path);
    return within_thresholds(r, o.fail_lsb, o.fail_percent) ? 0 : 1;
}

void reshape_to_window() {
    int w = 0, h = 0;
    g.backend->size(&w, &h);
    if (g.callbacks.reshape)
        g.callbacks.reshape(w, h);
    else
        gl.Viewport(0, 0, w, h);  // GLUT's default reshape
}

}  // namespace

void require_init(const char *function) {
    if (!g.initialised)
        throw Error(kRuntimeFailure,
                    std::string(function) + ": called before glutInit (call glutInit(&argc, argv) first)");
}

void require_window(const char *function) {
    require_init(function);
    if (!g.backend)
        throw Error(kRuntimeFailure,
                    std::string(function) + ": called before glutCreateWindow");
}

bool stroke_join_dots() { return g.stroke_join_dots; }

// After the display callback drew a frame: a frame freeglut would not show,
// said once (offscreen and in a window). Under GLUT_DOUBLE it shows what
// glutSwapBuffers swaps; under GLUT_SINGLE what glFlush or glFinish (or
// glutSwapBuffers, which flushes there) sends.
void check_frame_shown(int swaps_before) {
    const bool offscreen = g.backend->offscreen();
    static bool said_open = false;
    if (!said_open && inside_begin_end()) {
        said_open = true;
        warning("the display callback returned between glBegin and glEnd (a glEnd is missing?): GL draws "
                "nothing of the open primitive, and the next frame's calls are made inside it");
    }
    static bool said = false;
    if (said || g.swaps != swaps_before) return;
    const bool flushed = take_program_flushed();
    if (g.request.mode & GLUT_DOUBLE) {
        said = true;
        warning(std::string("the display callback returned without glutSwapBuffers: under GLUT_DOUBLE freeglut's "
                            "window shows none of this frame") +
                (offscreen ? " (lightlab wrote the back buffer it drew into)" : ""));
    } else if (!flushed) {
        said = true;
        warning(std::string("the display callback returned without glFlush or glFinish: under GLUT_SINGLE a "
                            "window may show none of this frame") +
                (offscreen ? " (lightlab wrote what was drawn)" : ""));
    }
}

// A window's display callback, and the same checks as offscreen after it.
void window_display() {
    const int swaps_before = g.swaps;
    take_program_flushed();
    g.callbacks.display();
    check_frame_shown(swaps_before);
}

// --explain X,Y: the explanation of the last frame (a window's first).
void explain_if_asked() {
    const Options &o = g.options;
    if (o.explain_x < 0 || !g.written) return;
    if (std::string(g.backend->name()) == "reference")
        explain_report_reference(o, g.frame);
    else
        explain_report_mesa(o, g.backend->name(), g.frame);
    if (!g.explain_temp_output.empty()) std::remove(g.explain_temp_output.c_str());
}

// The window's parameter panel, over the frame about to be shown.
void draw_panel_if_open() {
    if (!g.backend || g.backend->offscreen() || !panel_open()) return;
    int w = 0, h = 0;
    g.backend->size(&w, &h);
    panel_draw(w, h);
}

// Offscreen timers: each due by virtual time `until`, earliest first (in the
// order they were set when due together), with the clock at its due time.
void fire_timers(long long until) {
    for (long long fired = 0;; fired++) {
        auto next = g.timers.end();
        for (auto it = g.timers.begin(); it != g.timers.end(); ++it)
            if (it->due_ms <= until && (next == g.timers.end() || it->due_ms < next->due_ms)) next = it;
        if (next == g.timers.end()) return;
        if (fired == 1000000) {
            warning("more than a million timer callbacks were due in one frame; the rest wait for the next frame");
            return;
        }
        const Timer t = *next;
        g.timers.erase(next);
        g.virtual_ms = std::max(g.virtual_ms, t.due_ms);
        t.func(t.value);
    }
}

// glutMainLoop offscreen: --frames N frames of virtual time, frame k at
// k/F seconds (--fps F), in freeglut's order within a pass of its loop: the
// timers that are due, the display callback if a redisplay is pending (the
// first frame always), then the idle callback. A frame without a display
// keeps the last image, as a window would. --time displays every frame and
// reads back only the last.
void run_offscreen() {
    reshape_to_window();
    const Options &o = g.options;
    std::vector<double> ms;
    for (int k = 0; k < o.frames && !g.leave; k++) {
        g.frame_index = k;
        if (k > 0) {
            const long long tick = std::llround(k * 1000.0 / o.fps);
            fire_timers(tick);
            g.virtual_ms = std::max(g.virtual_ms, tick);
        }
        if (g.redisplay || o.time) {
            g.redisplay = false;
            explain_frame_start();
            const auto t0 = std::chrono::steady_clock::now();
            g.captured = o.time && k + 1 < o.frames;
            const int swaps_before = g.swaps;
            take_program_flushed();
            g.callbacks.display();
            check_frame_shown(swaps_before);
            capture_frame("the end of the display callback");
            gl.Finish();
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        } else if (g.want_capture && has_frame_number(o.output) && !g.animation) {
            write_image(g.frame, frame_file(o.output, k));  // no redisplay: the window still shows the last
        }
        if (g.animation) g.frames.push_back(g.frame);  // displayed now, or the last one again
        if (g.callbacks.idle && k + 1 < o.frames) g.callbacks.idle();
    }
    if (g.animation && !g.frames.empty()) {
        write_animation(g.frames, o.output, o.fps);
        g.written = true;
    }
    if (o.time && ms.size() > 1) {
        std::vector<double> rest(ms.begin() + 1, ms.end());
        std::sort(rest.begin(), rest.end());
        int w = 0, h = 0;
        g.backend->size(&w, &h);
        std::fprintf(stderr, "%s: %s %dx%d: median frame %.3f ms over %zu frames (first %.3f ms)\n",
                     program_name().c_str(), g.backend->name(), w, h, rest[rest.size() / 2], rest.size(), ms[0]);
    }
}

}  // namespace ll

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

int glutCreateWindow(const char *title) {
    guarded([&] {
        require_init("glutCreateWindow");
        if (g.backend)
            throw Error(kRuntimeFailure, "glutCreateWindow: lightlab programs have one window");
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
        const std::string name = choose_backend();
        if (g.pad_width > 0 && name == "glfw")
            throw Error(kUsageError, "--aspect pad: for offscreen images (a window is the size its student makes "
                                     "it): use --backend osmesa, egl or reference");
        auto backend = make_backend(name);
        if (backend->offscreen() && g.options.output.empty()) {
            g.options.output = program_name() + ".png";
            check_output_path(g.options.output);
        }
        g.want_capture = !g.options.output.empty();
        // An animated GIF: every frame into one file (offscreen, more than one frame).
        g.animation = g.want_capture && backend->offscreen() && g.options.frames > 1 && !g.options.time &&
                      !has_frame_number(g.options.output) && image_extension(g.options.output) == "gif";
        if (g.pad_width > 0 && !g.options.quiet)
            std::fprintf(stderr, "%s: --aspect pad: rendered %dx%d, the program's square, and padded to %dx%d with "
                                 "its clear colour\n",
                         program_name().c_str(), r.width, r.height, g.pad_width, g.pad_height);
        if (g.options.explain_x >= 0) {
            if (g.options.output.empty()) {  // a window: its first frame, in a file of lightlab's own
                char path[] = "/tmp/lightlab-explain-window-XXXXXX.png";
                const int fd = mkstemps(path, 4);
                if (fd < 0) throw Error(kRuntimeFailure, "--explain: cannot make a temporary file");
                close(fd);
                g.options.output = path;
                g.explain_temp_output = path;
            }
        }
        std::string reference_target;  // --info's line: which Mesa's quirks the reference copies
        if (name == "reference") reference_target = resolve_reference_target(g.options.reference, g.options.quiet);
        r.options = &g.options;
        backend->create(r);
        g.backend = std::move(backend);
        // --shading phong off the reference: lightlab's GLSL program (phong_glsl.cpp).
        if (g.options.shading == "phong" && name != "reference") start_phong_shading(name);
        if (g.options.explain_x >= 0) {
            int w = 0, h = 0;
            g.backend->size(&w, &h);
            if (g.options.explain_x >= w || g.options.explain_y >= h)
                throw Error(kUsageError, "--explain " + std::to_string(g.options.explain_x) + "," +
                                             std::to_string(g.options.explain_y) + ": outside the " +
                                             std::to_string(w) + "x" + std::to_string(h) + " image (x from 0 to " +
                                             std::to_string(w - 1) + ", y from 0 to " + std::to_string(h - 1) +
                                             ", the top row 0)");
        }
        record_given_values(!g.backend->offscreen());  // for the window's parameter panel
        apply_overrides();
        if (g.options.info) {
            auto str = [](GLenum e) {
                const GLubyte *s = gl.GetString(e);
                return s ? reinterpret_cast<const char *>(s) : "(null)";
            };
            std::fprintf(stderr, "%s: backend: %s (%s)\n", program_name().c_str(), g.backend->name(),
                         g.backend->describe().c_str());
            std::fprintf(stderr, "%s: GL_VENDOR: %s\n", program_name().c_str(), str(GL_VENDOR));
            std::fprintf(stderr, "%s: GL_RENDERER: %s\n", program_name().c_str(), str(GL_RENDERER));
            std::fprintf(stderr, "%s: GL_VERSION: %s\n", program_name().c_str(), str(GL_VERSION));
            if (name == "reference") {
                std::fprintf(stderr, "%s: quirks: %s (--reference %s)\n", program_name().c_str(),
                             reference_target.c_str(), g.options.reference.c_str());
            } else {
                bool measured = false;
                const std::string set = quirk_set_for(str(GL_VERSION), &measured);
                std::fprintf(stderr, "%s: quirks: the reference copies %s for this Mesa%s\n", program_name().c_str(),
                             set.c_str(), measured ? "" : " (not a measured release: the newest measured one's)");
            }
            if (g.options.shading == "phong")
                std::fprintf(stderr, "%s: --shading phong: %s\n", program_name().c_str(),
                             name == "reference" ? "the reference's per-fragment light_vertex"
                                                 : ("lightlab's GLSL program, GLSL " + phong_shading_language()).c_str());
        }
    });
    return 1;
}

void glutDisplayFunc(void (*func)(void)) { g.callbacks.display = func; }
void glutReshapeFunc(void (*func)(int, int)) { g.callbacks.reshape = func; }
void glutKeyboardFunc(void (*func)(unsigned char, int, int)) { g.callbacks.keyboard = func; }
void glutSpecialFunc(void (*func)(int, int, int)) { g.callbacks.special = func; }
void glutMouseFunc(void (*func)(int, int, int, int)) { g.callbacks.mouse = func; }
void glutMotionFunc(void (*func)(int, int)) { g.callbacks.motion = func; }
void glutIdleFunc(void (*func)(void)) { g.callbacks.idle = func; }

void glutKeyboardUpFunc(void (*func)(unsigned char, int, int)) { g.callbacks.keyboard_up = func; }
void glutSpecialUpFunc(void (*func)(int, int, int)) { g.callbacks.special_up = func; }
void glutPassiveMotionFunc(void (*func)(int, int)) { g.callbacks.passive_motion = func; }
void glutEntryFunc(void (*func)(int)) { g.callbacks.entry = func; }
void glutVisibilityFunc(void (*func)(int)) { g.callbacks.visibility = func; }
void glutCloseFunc(void (*func)(void)) { g.callbacks.close = func; }
void glutWMCloseFunc(void (*func)(void)) { g.callbacks.close = func; }
void glutMouseWheelFunc(void (*func)(int, int, int, int)) { g.callbacks.mouse_wheel = func; }
void glutIgnoreKeyRepeat(int ignore) { g.callbacks.ignore_key_repeat = ignore != 0; }
void glutSetKeyRepeat(int) {}  // freeglut: the X server's global setting; lightlab leaves it alone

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
void glutSetOption(GLenum what, int value) {
    if (what == GLUT_ACTION_ON_WINDOW_CLOSE) g.close_action = value;
    if (what == GLUT_STROKE_FONT_DRAW_JOIN_DOTS) g.stroke_join_dots = value != 0;
    // Other freeglut options (GLUT_RENDERING_CONTEXT, multisampling, ...)
    // have no effect on lightlab's one context.
}

void glutTimerFunc(unsigned int millis, void (*func)(int), int value) {
    if (!func) return;
    // Offscreen a timer of 0 ms is due a millisecond later: in virtual time
    // one that sets itself again would otherwise never let the clock move.
    g.timers.push_back({std::chrono::steady_clock::now() + std::chrono::milliseconds(millis),
                        g.virtual_ms + std::max<long long>(millis, 1), func, value});
}

void glutPostRedisplay(void) { g.redisplay = true; }

void glutSwapBuffers(void) {
    guarded([] {
        require_window("glutSwapBuffers");
        g.swaps++;
        capture_frame("glutSwapBuffers");
        draw_panel_if_open();
        g.backend->swap_buffers();
    });
}

void glutLeaveMainLoop(void) { g.leave = true; }

void glutMainLoopEvent(void) {
    // Offscreen: what glutMainLoop does (the first frame, saved, the end).
    // In a window: one pass of the loop.
    guarded([] {
        require_window("glutMainLoopEvent");
        if (g.backend->offscreen()) return glutMainLoop();
        Callbacks cb = g.callbacks;
        if (!g.backend->run_once(cb, g.redisplay, g.leave)) {
            if (g.callbacks.close) g.callbacks.close();
            if (g.close_action == GLUT_ACTION_EXIT) leave(0);
        }
    });
}

void glutMainLoop(void) {
    guarded([] {
        require_window("glutMainLoop");
        if (!g.callbacks.display)
            throw Error(kRuntimeFailure,
                        "glutMainLoop: no display callback registered (call glutDisplayFunc first)");
        g.in_main_loop = true;
        if (g.backend->offscreen()) {
            run_offscreen();
            explain_if_asked();
            int status = 0;
            if (!g.options.compare_backend.empty()) status = run_compare();
            leave(status);
        }
        // A window: the backend delivers events; timers run from the idle path.
        Callbacks cb = g.callbacks;
        cb.display = window_display;
        g.backend->run_loop(cb, g.redisplay, g.leave, [](bool displayed) {
            if (g.want_capture) return displayed && finish_frame();
            if (displayed && !(g.request.mode & GLUT_DOUBLE) && panel_open()) {
                draw_panel_if_open();  // a single-buffered window shows what is flushed
                gl.Flush();
            }
            {
                // Fire due timers between frames.
                auto now = std::chrono::steady_clock::now();
                std::vector<Timer> due;
                for (auto it = g.timers.begin(); it != g.timers.end();) {
                    if (it->due <= now) {
                        due.push_back(*it);
                        it = g.timers.erase(it);
                    } else {
                        ++it;
                    }
                }
                for (auto &t : due) t.func(t.value);
            }
            g.captured = false;
            return false;
        });
        if (g.want_capture && g.written) explain_if_asked();  // --output or --explain: the first frame
        // The window closed, or glutLeaveMainLoop: freeglut's close action.
        g.in_main_loop = false;
        if (g.close_action == GLUT_ACTION_EXIT) leave(0);
    });
}

// One GL integer of the current context; 0 before there is one.
static int gl_integer(GLenum pname) {
    GLint v = 0;
    if (g.backend && gl.GetIntegerv) gl.GetIntegerv(pname, &v);
    return v;
}

int glutGet(GLenum what) {
    int w = 0, h = 0;
    if (g.backend) g.backend->size(&w, &h);
    switch (what) {
    case GLUT_WINDOW_WIDTH: return w;
    case GLUT_WINDOW_HEIGHT: return h;
    case GLUT_WINDOW_X: return g.request.x < 0 ? 0 : g.request.x;
    case GLUT_WINDOW_Y: return g.request.y < 0 ? 0 : g.request.y;
    case GLUT_WINDOW_DOUBLEBUFFER: return (g.request.mode & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_SCREEN_WIDTH: return w;
    case GLUT_SCREEN_HEIGHT: return h;
    case GLUT_INIT_WINDOW_X: return g.request.x;
    case GLUT_INIT_WINDOW_Y: return g.request.y;
    case GLUT_INIT_WINDOW_WIDTH: return g.request.width;
    case GLUT_INIT_WINDOW_HEIGHT: return g.request.height;
    case GLUT_INIT_DISPLAY_MODE: return static_cast<int>(g.request.mode);
    case GLUT_ACTION_ON_WINDOW_CLOSE: return g.close_action;
    case GLUT_VERSION: return 30400;  // freeglut 3.4's behaviour
    case GLUT_FULL_SCREEN: return g.backend && g.backend->fullscreen() ? 1 : 0;
    case GLUT_INIT_STATE: return g.initialised ? 1 : 0;
    case GLUT_WINDOW_CURSOR: return g.cursor;
    case GLUT_ELAPSED_TIME:
        // Offscreen the clock is virtual and stands at 0: a frame that
        // depends on the time is the same image on every run (a window has
        // the real milliseconds since glutInit).
        if (g.backend && g.backend->offscreen()) return static_cast<int>(g.virtual_ms);
        return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                    std::chrono::steady_clock::now() - g.start)
                                    .count());
    // The framebuffer's own sizes, read from GL as freeglut reads them from
    // the visual; 0 before glutCreateWindow.
    case GLUT_WINDOW_RED_SIZE: return gl_integer(GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE: return gl_integer(GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE: return gl_integer(GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE: return gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_DEPTH_SIZE: return gl_integer(GL_DEPTH_BITS);
    case GLUT_WINDOW_STENCIL_SIZE: return gl_integer(GL_STENCIL_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE: return gl_integer(GL_ACCUM_RED_BITS);
    case GLUT_WINDOW_ACCUM_GREEN_SIZE: return gl_integer(GL_ACCUM_GREEN_BITS);
    case GLUT_WINDOW_ACCUM_BLUE_SIZE: return gl_integer(GL_ACCUM_BLUE_BITS);
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return gl_integer(GL_ACCUM_ALPHA_BITS);
    case GLUT_WINDOW_BUFFER_SIZE:
        return gl_integer(GL_RED_BITS) + gl_integer(GL_GREEN_BITS) + gl_integer(GL_BLUE_BITS) +
               gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_STEREO: case GLUT_WINDOW_NUM_SAMPLES: case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_NUM_CHILDREN: case GLUT_WINDOW_PARENT: case GLUT_WINDOW_SRGB:
    case GLUT_WINDOW_FORMAT_ID: case GLUT_WINDOW_BORDER_WIDTH: case GLUT_WINDOW_HEADER_HEIGHT:
        return 0;  // one window, no parent, no multisampling, no frame offscreen
    case GLUT_DISPLAY_MODE_POSSIBLE: return 1;
    // freeglut computes these from the X screen; lightlab's screen is the
    // window's size at 96 dots an inch.
    case GLUT_SCREEN_WIDTH_MM: return static_cast<int>(w * 25.4 / 96.0 + 0.5);
    case GLUT_SCREEN_HEIGHT_MM: return static_cast<int>(h * 25.4 / 96.0 + 0.5);
    case GLUT_RENDERING_CONTEXT: return GLUT_CREATE_NEW_CONTEXT;
    case GLUT_DIRECT_RENDERING: return GLUT_TRY_DIRECT_CONTEXT;
    case GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: return 0;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: return g.stroke_join_dots ? 1 : 0;
    default:
        std::fprintf(stderr, "%s: glutGet(0x%04X): not supported by lightlab, returning -1\n",
                     program_name().c_str(), what);
        return -1;  // freeglut's answer for an unknown query
    }
}

// freeglut 3.4 on X11, for a keyboard and a three-button mouse (GLFW does
// not count the mouse's buttons) and no other device.
int glutDeviceGet(GLenum query) {
    switch (query) {
    case GLUT_HAS_KEYBOARD: case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    case GLUT_HAS_SPACEBALL: case GLUT_HAS_DIAL_AND_BUTTON_BOX: case GLUT_HAS_TABLET:
    case GLUT_NUM_SPACEBALL_BUTTONS: case GLUT_NUM_BUTTON_BOX_BUTTONS: case GLUT_NUM_DIALS:
    case GLUT_NUM_TABLET_BUTTONS: case GLUT_HAS_JOYSTICK: case GLUT_OWNS_JOYSTICK:
    case GLUT_JOYSTICK_BUTTONS: case GLUT_JOYSTICK_AXES: case GLUT_JOYSTICK_POLL_RATE:
        return 0;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT: return g.callbacks.ignore_key_repeat ? 1 : 0;
    case GLUT_DEVICE_KEY_REPEAT: return GLUT_KEY_REPEAT_DEFAULT;
    default:
        std::fprintf(stderr, "%s: glutDeviceGet(0x%04X): not a device query, returning -1\n",
                     program_name().c_str(), query);
        return -1;
    }
}

int glutGetModifiers(void) { return g.backend ? g.backend->modifiers() : 0; }

// The solids: freeglut exits when glutInit has not run; so does lightlab.
// A solid that freeglut refuses is a sentence naming the call.
#define LL_SOLID(fn, call)                                                    \
    guarded([&] {                                                             \
        require_window(fn);                                                   \
        try {                                                                 \
            draw(call);                                                       \
        } catch (const Error &e) {                                            \
            throw Error(e.code, std::string(fn) + ": " + e.what());           \
        }                                                                     \
        gl_error_from(fn);                                                    \
    })

void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) {
    explain_draw("glutSolidSphere",
                 {static_cast<double>(radius), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidSphere", solid_sphere(static_cast<GLfloat>(radius), slices, stacks));
}
void glutWireSphere(GLdouble radius, GLint slices, GLint stacks) {
    explain_draw("glutWireSphere",
                 {static_cast<double>(radius), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireSphere", wire_sphere(static_cast<GLfloat>(radius), slices, stacks));
}
void glutSolidCube(GLdouble size) {
    explain_draw("glutSolidCube", {static_cast<double>(size)});
    LL_SOLID("glutSolidCube", solid_cube(static_cast<GLfloat>(size)));
}
void glutWireCube(GLdouble size) {
    explain_draw("glutWireCube", {static_cast<double>(size)});
    LL_SOLID("glutWireCube", wire_cube(static_cast<GLfloat>(size)));
}
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutSolidCone",
                 {static_cast<double>(base), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidCone", solid_cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks));
}
void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutWireCone",
                 {static_cast<double>(base), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireCone", wire_cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks));
}
void glutSolidTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
    explain_draw("glutSolidTorus",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(sides), static_cast<double>(rings)});
    LL_SOLID("glutSolidTorus", solid_torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings));
}
void glutWireTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
    explain_draw("glutWireTorus",
                 {static_cast<double>(inner), static_cast<double>(outer), static_cast<double>(sides), static_cast<double>(rings)});
    LL_SOLID("glutWireTorus", wire_torus(static_cast<GLfloat>(inner), static_cast<GLfloat>(outer), sides, rings));
}

void glutSolidTeapot(GLdouble size) {
    explain_draw("glutSolidTeapot", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeapot", solid_teapot(static_cast<GLfloat>(size)));
}
void glutWireTeapot(GLdouble size) {
    explain_draw("glutWireTeapot", {static_cast<double>(size)});
    LL_SOLID("glutWireTeapot", wire_teapot(static_cast<GLfloat>(size)));
}
void glutSolidTeacup(GLdouble size) {
    explain_draw("glutSolidTeacup", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeacup", solid_teacup(static_cast<GLfloat>(size)));
}
void glutWireTeacup(GLdouble size) {
    explain_draw("glutWireTeacup", {static_cast<double>(size)});
    LL_SOLID("glutWireTeacup", wire_teacup(static_cast<GLfloat>(size)));
}
void glutSolidTeaspoon(GLdouble size) {
    explain_draw("glutSolidTeaspoon", {static_cast<double>(size)});
    LL_SOLID("glutSolidTeaspoon", solid_teaspoon(static_cast<GLfloat>(size)));
}
void glutWireTeaspoon(GLdouble size) {
    explain_draw("glutWireTeaspoon", {static_cast<double>(size)});
    LL_SOLID("glutWireTeaspoon", wire_teaspoon(static_cast<GLfloat>(size)));
}

void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutSolidCylinder",
                 {static_cast<double>(radius), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutSolidCylinder",
             solid_cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks));
}
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
    explain_draw("glutWireCylinder",
                 {static_cast<double>(radius), static_cast<double>(height), static_cast<double>(slices), static_cast<double>(stacks)});
    LL_SOLID("glutWireCylinder",
             wire_cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks));
}
void glutSolidTetrahedron(void) {
    explain_draw("glutSolidTetrahedron");
    LL_SOLID("glutSolidTetrahedron", solid_tetrahedron());
}
void glutWireTetrahedron(void) {
    explain_draw("glutWireTetrahedron");
    LL_SOLID("glutWireTetrahedron", wire_tetrahedron());
}
void glutSolidOctahedron(void) {
    explain_draw("glutSolidOctahedron");
    LL_SOLID("glutSolidOctahedron", solid_octahedron());
}
void glutWireOctahedron(void) {
    explain_draw("glutWireOctahedron");
    LL_SOLID("glutWireOctahedron", wire_octahedron());
}
void glutSolidDodecahedron(void) {
    explain_draw("glutSolidDodecahedron");
    LL_SOLID("glutSolidDodecahedron", solid_dodecahedron());
}
void glutWireDodecahedron(void) {
    explain_draw("glutWireDodecahedron");
    LL_SOLID("glutWireDodecahedron", wire_dodecahedron());
}
void glutSolidIcosahedron(void) {
    explain_draw("glutSolidIcosahedron");
    LL_SOLID("glutSolidIcosahedron", solid_icosahedron());
}
void glutWireIcosahedron(void) {
    explain_draw("glutWireIcosahedron");
    LL_SOLID("glutWireIcosahedron", wire_icosahedron());
}
void glutSolidRhombicDodecahedron(void) {
    explain_draw("glutSolidRhombicDodecahedron");
    LL_SOLID("glutSolidRhombicDodecahedron", solid_rhombic_dodecahedron());
}
void glutWireRhombicDodecahedron(void) {
    explain_draw("glutWireRhombicDodecahedron");
    LL_SOLID("glutWireRhombicDodecahedron", wire_rhombic_dodecahedron());
}
void glutSolidSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale) {
    explain_draw("glutSolidSierpinskiSponge", {static_cast<double>(num_levels), static_cast<double>(scale)});
    LL_SOLID("glutSolidSierpinskiSponge", solid_sierpinski_sponge(num_levels, offset, scale));
}
void glutWireSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale) {
    explain_draw("glutWireSierpinskiSponge", {static_cast<double>(num_levels), static_cast<double>(scale)});
    LL_SOLID("glutWireSierpinskiSponge", wire_sierpinski_sponge(num_levels, offset, scale));
}

#undef LL_SOLID

}  // extern "C"
