// glutMainLoop and what runs in it (freeglut's fg_main.c): offscreen, the
// frames of virtual time (--frames, --fps) with their timers and idle
// callback, each frame written; in a window, the backend's loop. Also the
// frame's capture, --compare's second run and --explain's report.
#include "glut_state.h"
#include "base/errors.h"
#include "base/process.h"
#include "dispatch/dispatch.h"
#include "image/compare.h"
#include "image/image.h"
#include "teach/explain.h"
#include "teach/panel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <unistd.h>

namespace ll {
namespace {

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
}  // namespace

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

namespace {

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

// The timers due by `until`, on the clock `due` names (a window's real
// time, or offscreen the virtual milliseconds): earliest first, in the
// order they were set when due together, one at a time, so that a timer a
// callback sets fires in the same pass if it is due by then, as freeglut's
// fgProcessTimers walks its list sorted by due time. Offscreen the clock
// stands at each timer's due time as it fires.
template <typename Time>
void fire_timers(Time until, Time Timer::*due) {
    for (long long fired = 0;; fired++) {
        auto next = g.timers.end();
        for (auto it = g.timers.begin(); it != g.timers.end(); ++it)
            if ((*it).*due <= until && (next == g.timers.end() || (*it).*due < (*next).*due)) next = it;
        if (next == g.timers.end()) return;
        if (fired == 1000000) {
            warning("more than a million timer callbacks were due in one frame; the rest wait for the next frame");
            return;
        }
        const Timer t = *next;
        g.timers.erase(next);
        if constexpr (std::is_same_v<Time, long long>) g.virtual_ms = std::max(g.virtual_ms, t.due_ms);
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
            fire_timers(tick, &Timer::due_ms);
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

}  // namespace
}  // namespace ll

using namespace ll;

extern "C" {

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
            fire_timers(std::chrono::steady_clock::now(), &Timer::due);  // between frames
            g.captured = false;
            return false;
        });
        if (g.want_capture && g.written) explain_if_asked();  // --output or --explain: the first frame
        // The window closed, or glutLeaveMainLoop: freeglut's close action.
        g.in_main_loop = false;
        if (g.close_action == GLUT_ACTION_EXIT) leave(0);
    });
}

}  // extern "C"
