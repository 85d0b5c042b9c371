// GLUT's state, and what GLUT's files ask of each other. GLUT is split by
// API area as freeglut splits it (fg_init.c, fg_window.c, fg_callbacks.c,
// fg_main.c, fg_state.c, fg_geometry.c): init.cpp, window.cpp,
// callbacks.cpp, main.cpp (the loop and virtual time), state.cpp (glutGet,
// glutSetOption), solids.cpp; devices.cpp, menu.cpp, font.cpp, stroke.cpp.
#pragma once

#include "backends/backend.h"
#include "base/options.h"
#include "image/image.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace ll {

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

// The one GLUT state of the process (state.cpp). Never destroyed: a program
// may end with exit() anywhere (in a callback, between glBegin and glEnd),
// and by the time static destructors would run, Mesa's own exit handlers
// have already torn down what a backend's destructor would touch
// (destroying the context then crashed OSMesa and hung EGL). The process's
// end releases it all.
extern Glut &g;

// glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS): the stroke fonts draw each
// strip's points again as GL_POINTS (stroke.cpp).
bool stroke_join_dots();

// GLUT's preconditions (state.cpp): throw Error "<function>: called before
// glutInit" / "... before glutCreateWindow", as freeglut stops there.
void require_init(const char *function);
void require_window(const char *function);

// How far a GLUT bitmap font reaches below its baseline, in pixels (font.cpp).
int bitmap_font_descent(void *font);

// main.cpp: the handler glutInit registers with atexit: a program that
// ended itself inside the main loop before its frame was complete.
void at_exit();

}  // namespace ll
