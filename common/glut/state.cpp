// GLUT's state (glut_state.h), its preconditions, glutSetOption and the
// state queries: glutGet, glutDeviceGet, glutGetModifiers (freeglut's
// fg_state.c).
#include "glut_state.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace ll {

Glut &g = *new Glut;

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

}  // namespace ll

using namespace ll;

extern "C" {

void glutSetOption(GLenum what, int value) {
    if (what == GLUT_ACTION_ON_WINDOW_CLOSE) g.close_action = value;
    if (what == GLUT_STROKE_FONT_DRAW_JOIN_DOTS) g.stroke_join_dots = value != 0;
    // Other freeglut options (GLUT_RENDERING_CONTEXT, multisampling, ...)
    // have no effect on lightlab's one context.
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

}  // extern "C"
