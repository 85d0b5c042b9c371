// The backend interface: what a backend is asked to do, and the backends
// this build has (registry.cpp).
#pragma once

#include <lightlab/glut.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/options.h"

namespace ll {

struct WindowRequest {
    int width = 300, height = 300;   // GLUT's default window size
    int x = -1, y = -1;              // -1: let the window system choose
    unsigned int mode = GLUT_RGB | GLUT_SINGLE;
    std::string title;
    // lightlab's options, for what a backend reads of them (the reference:
    // --shading, --explain); null outside a program's glutCreateWindow.
    const Options *options = nullptr;
};

// GLUT's pop-up menus as a window backend opens them: glut/menu.cpp keeps
// them and GLUT gives these hooks in its Callbacks.
struct MenuEntry {
    std::string label;
    int value;    // what the menu's callback gets
    int submenu;  // > 0: the menu it opens; 0: an entry; -1: its menu was destroyed
};
struct MenuView {
    std::vector<MenuEntry> entries;
    void *font;  // a GLUT_BITMAP_* font
};
struct MenuHooks {
    int (*attached)(int button) = nullptr;         // the menu on GLUT `button`, or 0
    const MenuView *(*view)(int id) = nullptr;     // menu `id` now, or nullptr
    void (*in_use)(bool in_use, int x, int y) = nullptr;  // opened (true) or all closed, at (x, y)
    void (*choose)(int id, int value) = nullptr;   // the user chose `value` of menu `id`
    int (*font_descent)(void *font) = nullptr;     // below the baseline of a GLUT_BITMAP_* font
};

// What a windowed backend calls back into GLUT with.
struct Callbacks {
    void (*display)(void) = nullptr;
    void (*reshape)(int, int) = nullptr;
    void (*keyboard)(unsigned char, int, int) = nullptr;
    void (*special)(int, int, int) = nullptr;
    void (*mouse)(int, int, int, int) = nullptr;
    void (*motion)(int, int) = nullptr;
    void (*idle)(void) = nullptr;
    void (*keyboard_up)(unsigned char, int, int) = nullptr;
    void (*special_up)(int, int, int) = nullptr;
    void (*passive_motion)(int, int) = nullptr;
    void (*entry)(int) = nullptr;
    void (*visibility)(int) = nullptr;
    void (*close)(void) = nullptr;
    void (*mouse_wheel)(int, int, int, int) = nullptr;
    bool ignore_key_repeat = false;  // glutIgnoreKeyRepeat
    MenuHooks menus;
};

// What the program asked of its window (freeglut's window calls); a
// windowed backend carries it out at the next pass of its loop.
struct WindowChange {
    std::string title;
    bool set_title = false;
    int width = 0, height = 0;  // > 0: glutReshapeWindow
    bool move = false;
    int x = 0, y = 0;           // glutPositionWindow
    int fullscreen = -1;        // 1 enter, 0 leave, -1 no change
    int show = -1;              // 0 show, 1 hide, 2 iconify
    int cursor = -1;            // GLUT_CURSOR_*
    bool warp = false;
    int warp_x = 0, warp_y = 0;
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual const char *name() const = 0;
    virtual bool offscreen() const = 0;
    // Creates the context and framebuffer, makes it current and fills `gl`.
    // Throws Error when the machine can't (a missing library or display) or
    // when the size is beyond what the backend allows (kUsageError).
    virtual void create(const WindowRequest &request) = 0;
    // The framebuffer's size now (a window can be resized).
    virtual void size(int *width, int *height) const = 0;
    // Where the context came from, for --info ("libOSMesa.so.8", ...).
    virtual std::string describe() const = 0;
    virtual void swap_buffers() {}
    // Windowed backends: run GLUT's loop until the window closes, Esc, or
    // `leave` becomes true. `tick(displayed)` runs after every pass of the
    // loop (displayed: a frame was drawn in it); it returns true to stop.
    virtual void run_loop(Callbacks &, bool &redisplay, bool &leave,
                          const std::function<bool(bool displayed)> &tick) {
        (void)redisplay; (void)leave; (void)tick;
    }
    // Keyboard modifiers during the current callback (GLUT_ACTIVE_*).
    virtual int modifiers() const { return 0; }
    // Windowed backends: carry out the program's window calls (title,
    // size, position, full screen, show/hide, cursor), and say whether the
    // window is full screen now.
    virtual void change_window(WindowChange &change) { change = WindowChange(); }
    virtual bool fullscreen() const { return false; }
    // One pass of run_loop (glutMainLoopEvent); false once the window closed.
    virtual bool run_once(Callbacks &, bool &redisplay, bool &leave) { (void)redisplay; (void)leave; return true; }
};

// Throws Error(kUsageError) when the request is larger than `backend`
// allows: "--size WxH: larger than the egl backend allows (at most MxN)".
void check_size(const char *backend, const WindowRequest &r, int max_width, int max_height);

// Each returns nullptr when this build has no such backend.
std::unique_ptr<Backend> make_osmesa_backend();
std::unique_ptr<Backend> make_egl_backend();
std::unique_ptr<Backend> make_glfw_backend();
std::unique_ptr<Backend> make_reference_backend();  // always built
// What the reference copies for --reference MODE (mesa, mesa-X.Y or spec),
// set in the reference before its context is made (backends/reference.cpp):
// `mesa` and `spec` look up the Mesa on this machine (LIGHTLAB_MESA_VERSION,
// else GL_VERSION of a 1x1 egl or osmesa context, which then sets
// LIGHTLAB_MESA_VERSION for the programs this one starts); a release the
// quirk table has not measured gets the newest measured one's, said once
// on stderr. Returns "mesa-25.0" or "spec (Mesa 25.0's rasterization)", for --info.
std::string resolve_reference_target(const std::string &mode, bool quiet);
// "mesa-25.0", the quirk set the reference copies for the Mesa whose
// GL_VERSION this is (and whether the table measured that release).
std::string quirk_set_for(const std::string &gl_version, bool *measured);

// The backends this build has, in the default order of preference.
std::vector<std::string> built_backends();
// The headless Mesa backend a tool renders with by default: osmesa where
// this build has it, else egl (Mesa 25.1 removed OSMesa).
std::string default_mesa_backend();
// True when glfw is built and a display answers (used for the default).
bool display_reachable();

// Mesa's backends (osmesa, egl on Mesa) call this before Mesa sees the
// environment: GALLIUM_DRIVER must be unset, llvmpipe or softpipe. Any other
// value crashes OSMesaCreateContextExt (Mesa 22.3) or fails EGL with a
// misleading hint, so it is refused here: Error(kUsageError).
void check_gallium_driver();

}  // namespace ll
