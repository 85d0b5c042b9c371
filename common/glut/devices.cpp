// The rest of freeglut's API: what a one-window, GL 1.x program may call
// beyond windows, callbacks, solids, fonts and menus (window.cpp, callbacks.cpp, solids.cpp,
// font.cpp, menu.cpp). Each answers as freeglut 3.4 does on X11
// for a machine without the device or the feature: the callbacks of input
// devices lightlab cannot read are kept and never fire, overlays, colour maps,
// game mode and video resizing are "not possible", and the context queries
// answer for lightlab's one compatibility context.
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "dispatch/gl_errors.h"

#include <GL/gl.h>

#include <cstdio>
#include <cstring>
#include <string>

// The exported gl* functions (dispatch.cpp): glutGetProcAddress returns them.
extern "C" {
#define LL_GL(ret, name, params, args) ret APIENTRY gl##name params;
#include "gl_entry_points.h"
#undef LL_GL
}

namespace ll {
namespace {

struct Context {
    void *window_data = nullptr;
    void (*window_status)(int) = nullptr;
};
Context &state() {
    static Context *c = new Context;  // never destroyed: callbacks may run during exit()
    return *c;
}

// glutWindowStatusFunc through the visibility callback freeglut derives it
// from: visible is GLUT_FULLY_RETAINED, not visible GLUT_HIDDEN.
void window_status_from_visibility(int visible) {
    if (state().window_status) state().window_status(visible ? GLUT_FULLY_RETAINED : GLUT_HIDDEN);
}

// glutInitDisplayString's words (freeglut fg_display.c's list): those that
// name a mode bit set it; the others (and any "=value" comparisons) ask for
// what lightlab's one framebuffer has anyway.
unsigned mode_from_string(const std::string &s) {
    unsigned mode = GLUT_RGBA | GLUT_SINGLE;
    size_t at = 0;
    while (at < s.size()) {
        const size_t end = s.find_first_of(" \t", at);
        std::string word = s.substr(at, end == std::string::npos ? std::string::npos : end - at);
        at = end == std::string::npos ? s.size() : end + 1;
        word = word.substr(0, word.find_first_of("=<>!~"));
        if (word == "double") mode |= GLUT_DOUBLE;
        else if (word == "depth") mode |= GLUT_DEPTH;
        else if (word == "stencil") mode |= GLUT_STENCIL;
        else if (word == "alpha") mode |= GLUT_ALPHA;
        else if (word == "acc" || word == "acca") mode |= GLUT_ACCUM;
        else if (word == "samples") mode |= GLUT_MULTISAMPLE;
        else if (word == "index") mode |= GLUT_INDEX;
    }
    return mode;
}

}  // namespace
}  // namespace ll

using namespace ll;

extern "C" {

void glutInitDisplayString(const char *displayMode) {
    if (displayMode) glutInitDisplayMode(mode_from_string(displayMode));
}
// lightlab has one context, GL 1.x compatibility, whatever a program asks for.
void glutInitContextVersion(int, int) {}
void glutInitContextFlags(int) {}
void glutInitContextProfile(int) {}
// lightlab's errors are its own sentences on stderr; the handlers are kept.
void glutInitErrorFunc(void (*)(const char *, va_list)) {}
void glutInitWarningFunc(void (*)(const char *, va_list)) {}
// freeglut's glutExit tears GLUT down and returns; lightlab leaves the main
// loop, after which the program's own code runs as after glutMainLoop.
void glutExit(void) { glutLeaveMainLoop(); }

int glutCreateSubWindow(int, int, int, int, int) {
    die(kRuntimeFailure, "glutCreateSubWindow: lightlab draws into one window, and subwindows are not "
                         "supported (draw the second view into a glViewport of the main window)");
}
void glutPushWindow(void) {}  // stacking order: one window
void glutPopWindow(void) {}
void glutSetWindowData(void *data) { state().window_data = data; }
void *glutGetWindowData(void) { return state().window_data; }
void glutWindowStatusFunc(void (*callback)(int)) {
    state().window_status = callback;
    glutVisibilityFunc(callback ? window_status_from_visibility : nullptr);
}
// Kept, never fired: window moves, application pause/resume (mobile
// platforms), context re-creation, and the devices lightlab cannot read.
void glutPositionFunc(void (*)(int, int)) {}
void glutAppStatusFunc(void (*)(int)) {}
void glutInitContextFunc(void (*)(void)) {}
void glutSpaceballMotionFunc(void (*)(int, int, int)) {}
void glutSpaceballRotateFunc(void (*)(int, int, int)) {}
void glutSpaceballButtonFunc(void (*)(int, int)) {}
void glutButtonBoxFunc(void (*)(int, int)) {}
void glutDialsFunc(void (*)(int, int)) {}
void glutTabletMotionFunc(void (*)(int, int)) {}
void glutTabletButtonFunc(void (*)(int, int, int, int)) {}
void glutMultiEntryFunc(void (*)(int, int)) {}
void glutMultiButtonFunc(void (*)(int, int, int, int, int)) {}
void glutMultiMotionFunc(void (*)(int, int, int)) {}
void glutMultiPassiveFunc(void (*)(int, int, int)) {}
void glutJoystickFunc(void (*)(unsigned int, int, int, int), int) {}
void glutForceJoystickFunc(void) {}
// No joystick: freeglut's answers for a joystick that is not there.
int glutJoystickNotWorking(int) { return 1; }
int glutJoystickGetNumAxes(int) { return 0; }
int glutJoystickGetNumButtons(int) { return 0; }
float glutJoystickGetDeadBand(int, int) { return 0.0f; }
void glutJoystickSetDeadBand(int, int, float) {}
float glutJoystickGetSaturation(int, int) { return 0.0f; }
void glutJoystickSetSaturation(int, int, float) {}
void glutJoystickSetMinRange(int, float *) {}
void glutJoystickSetMaxRange(int, float *) {}
void glutJoystickSetCenter(int, float *) {}
void glutJoystickGetMinRange(int, float *) {}
void glutJoystickGetMaxRange(int, float *) {}
void glutJoystickGetCenter(int, float *) {}

int glutLayerGet(GLenum query) {
    switch (query) {
    case GLUT_OVERLAY_POSSIBLE: case GLUT_HAS_OVERLAY: case GLUT_TRANSPARENT_INDEX:
    case GLUT_NORMAL_DAMAGED:
        return 0;
    case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
    case GLUT_OVERLAY_DAMAGED: return -1;
    default:
        std::fprintf(stderr, "%s: glutLayerGet(0x%04X): not a layer query, returning -1\n",
                     program_name().c_str(), query);
        return -1;
    }
}

// Whole words of GL_EXTENSIONS, as freeglut matches them; 0 without a context.
int glutExtensionSupported(const char *extension) {
    if (!extension || !*extension || std::strchr(extension, ' ') || !gl.GetString) return 0;
    const char *all = reinterpret_cast<const char *>(gl.GetString(GL_EXTENSIONS));
    if (!all) return 0;
    const size_t n = std::strlen(extension);
    for (const char *p = all; (p = std::strstr(p, extension)) != nullptr; p += n)
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
    return 0;
}

// Every pending GL error, one line each, named as gluErrorString names it.
void glutReportErrors(void) {
    if (!gl.GetError) return;
    for (GLenum e; (e = take_gl_error()) != GL_NO_ERROR;)
        std::fprintf(stderr, "%s: GL error: %s\n", program_name().c_str(),
                     reinterpret_cast<const char *>(gluErrorString(e)));
}

// The GL entry points lightlab exports, by name ("glLightfv"); nullptr for
// any other name (lightlab has no GL beyond 1.x to offer).
GLUTproc glutGetProcAddress(const char *procName) {
    if (!procName) return nullptr;
#define LL_GL(ret, name, params, args) \
    if (std::strcmp(procName, "gl" #name) == 0) return reinterpret_cast<GLUTproc>(&gl##name);
#include "gl_entry_points.h"
#undef LL_GL
    return nullptr;
}

// freeglut: the multisample counts the visuals offer; lightlab's one
// framebuffer has no multisampling.
int *glutGetModeValues(GLenum, int *size) {
    if (size) *size = 0;
    return nullptr;
}
// freeglut's shader path (a GLSL program's attribute locations): lightlab
// draws the solids with GL 1.1 arrays, the path freeglut takes while no
// program sets these.
void glutSetVertexAttribCoord3(GLint) {}
void glutSetVertexAttribNormal(GLint) {}
void glutSetVertexAttribTexCoord2(GLint) {}

// Game mode: lightlab's window in full screen.
void glutGameModeString(const char *) {}
int glutEnterGameMode(void) {
    const int window = glutGetWindow() ? glutGetWindow() : glutCreateWindow("lightlab");
    glutFullScreen();
    return window;
}
void glutLeaveGameMode(void) { glutLeaveFullScreen(); }
int glutGameModeGet(GLenum query) {
    switch (query) {
    case GLUT_GAME_MODE_ACTIVE: return glutGet(GLUT_FULL_SCREEN);
    case GLUT_GAME_MODE_POSSIBLE: return 1;
    case GLUT_GAME_MODE_WIDTH: return glutGet(GLUT_WINDOW_WIDTH);
    case GLUT_GAME_MODE_HEIGHT: return glutGet(GLUT_WINDOW_HEIGHT);
    case GLUT_GAME_MODE_PIXEL_DEPTH: return 24;
    case GLUT_GAME_MODE_REFRESH_RATE: return 60;
    case GLUT_GAME_MODE_DISPLAY_CHANGED: return 0;
    default: return -1;
    }
}
// Video resizing: freeglut on X11 reports it impossible and ignores the calls.
int glutVideoResizeGet(GLenum query) { return query == GLUT_VIDEO_RESIZE_POSSIBLE ? 0 : -1; }
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}
// Colour-index mode (GLUT_INDEX) is not lightlab's: its framebuffer is RGBA,
// where freeglut's colour-map calls do nothing and glutGetColor answers -1.
void glutSetColor(int, GLfloat, GLfloat, GLfloat) {}
GLfloat glutGetColor(int, int) { return -1.0f; }
void glutCopyColormap(int) {}
// Overlays: freeglut has none on X11 (glutLayerGet(GLUT_OVERLAY_POSSIBLE) is 0).
void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}
void glutOverlayDisplayFunc(void (*)(void)) {}

}  // extern "C"
