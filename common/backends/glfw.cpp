// The glfw backend: a real window (also under Xvfb), GLUT's event loop.
#include "backend.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "teach/phong.h"
#include "glfw_menu.h"
#include "teach/panel.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace ll {
namespace {

std::string g_glfw_error;

void on_error(int, const char *description) { g_glfw_error = description ? description : ""; }

// glfwInit, on X11 when there is no Wayland display. GLFW 3.4 and later
// try every platform they were built with, Wayland first, and libwayland's
// connect prints "error: XDG_RUNTIME_DIR is invalid or not set in the
// environment." on stderr wherever that variable is unset (a container, a
// CI runner, sudo): a line of someone else's on the program's stderr,
// about a platform it does not use. GLFW 3.3 has X11 only.
int init_glfw() {
    glfwSetErrorCallback(on_error);
#if GLFW_VERSION_MAJOR > 3 || (GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 4)
    const char *wl = std::getenv("WAYLAND_DISPLAY");
    if (!(wl && *wl) && glfwPlatformSupported(GLFW_PLATFORM_X11)) glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
    return glfwInit();
}

class GlfwBackend final : public Backend {
public:
    ~GlfwBackend() override {
        menus_.reset();
        if (window_) glfwDestroyWindow(window_);
        glfwTerminate();
    }
    const char *name() const override { return "glfw"; }
    bool offscreen() const override { return false; }
    std::string describe() const override {
        return std::string("GLFW ") + glfwGetVersionString();
    }
    void size(int *w, int *h) const override { glfwGetFramebufferSize(window_, w, h); }
    int modifiers() const override { return modifiers_; }
    void swap_buffers() override { glfwSwapBuffers(window_); }

    void create(const WindowRequest &r) override {
        if (!init_glfw()) {
            const char *display = std::getenv("DISPLAY");
            throw Error(kRuntimeFailure,
                        std::string("--backend glfw: cannot open a window: ") +
                            (display && *display ? "the display " + std::string(display) +
                                                       " does not answer (" + g_glfw_error + ")"
                                                 : "DISPLAY is not set") +
                            " (run under xvfb-run, or use --backend osmesa or egl)");
        }
        glfwWindowHint(GLFW_DOUBLEBUFFER, (r.mode & GLUT_DOUBLE) ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_DEPTH_BITS, (r.mode & GLUT_DEPTH) ? 24 : 0);
        glfwWindowHint(GLFW_STENCIL_BITS, (r.mode & GLUT_STENCIL) ? 8 : 0);
        glfwWindowHint(GLFW_ALPHA_BITS, (r.mode & GLUT_ALPHA) ? 8 : 0);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);  // any version, compatibility
        glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
        window_ = glfwCreateWindow(r.width, r.height, r.title.c_str(), nullptr, nullptr);
        if (!window_)
            throw Error(kRuntimeFailure, "--backend glfw: cannot create a " +
                                             std::to_string(r.width) + "x" +
                                             std::to_string(r.height) + " OpenGL window (" +
                                             g_glfw_error + ")");
        if (r.x >= 0 && r.y >= 0) glfwSetWindowPos(window_, r.x, r.y);
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
        const auto loader = [](const char *n) { return reinterpret_cast<void *>(glfwGetProcAddress(n)); };
        fill_gl_table("glfw", loader);
        load_shader_entries("glfw", loader);
        GLint max_vp[2] = {0, 0};
        gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
        check_size("glfw", r, max_vp[0], max_vp[1]);
        glfwSetWindowUserPointer(window_, this);
        glfwSetFramebufferSizeCallback(window_, [](GLFWwindow *w, int, int) {
            self(w)->resized_ = true;
        });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow *w) {
            if (self(w)->redisplay_) *self(w)->redisplay_ = true;
        });
        glfwSetKeyCallback(window_, on_key);
        glfwSetCharCallback(window_, on_char);
        glfwSetMouseButtonCallback(window_, on_mouse_button);
        glfwSetCursorPosCallback(window_, on_cursor);
        glfwSetScrollCallback(window_, on_scroll);
        glfwSetCursorEnterCallback(window_, on_enter);
        glfwSetWindowIconifyCallback(window_, on_iconify);
        menus_ = std::make_unique<MenuPopups>(window_);
    }

    void run_loop(Callbacks &cb, bool &redisplay, bool &leave,
                  const std::function<bool(bool)> &tick) override {
        while (!leave) {
            bool displayed = false;
            if (!step(cb, redisplay, &displayed)) break;
            if (tick(displayed)) return;
            wait(cb);
        }
    }

    bool run_once(Callbacks &cb, bool &redisplay, bool &leave) override {
        (void)leave;
        bool displayed = false;
        glfwPollEvents();
        return step(cb, redisplay, &displayed);
    }

    bool fullscreen() const override { return glfwGetWindowMonitor(window_) != nullptr; }

    void change_window(WindowChange &c) override {
        if (c.set_title) glfwSetWindowTitle(window_, c.title.c_str());
        if (c.width > 0 && c.height > 0) glfwSetWindowSize(window_, c.width, c.height);
        if (c.move) glfwSetWindowPos(window_, c.x, c.y);
        if (c.fullscreen == 1 && !fullscreen()) {
            glfwGetWindowPos(window_, &saved_x_, &saved_y_);
            glfwGetWindowSize(window_, &saved_w_, &saved_h_);
            if (GLFWmonitor *m = glfwGetPrimaryMonitor()) {
                const GLFWvidmode *mode = glfwGetVideoMode(m);
                glfwSetWindowMonitor(window_, m, 0, 0, mode->width, mode->height, mode->refreshRate);
            }
        } else if (c.fullscreen == 0 && fullscreen()) {
            glfwSetWindowMonitor(window_, nullptr, saved_x_, saved_y_, saved_w_, saved_h_, GLFW_DONT_CARE);
        }
        if (c.show == 0) glfwShowWindow(window_);
        if (c.show == 1) glfwHideWindow(window_);
        if (c.show == 2) glfwIconifyWindow(window_);
        if (c.cursor >= 0) {
            // GLUT's cursors as the nearest of GLFW's standard ones.
            if (cursor_) glfwDestroyCursor(cursor_);
            cursor_ = nullptr;
            int shape = 0;
            switch (c.cursor) {
            case GLUT_CURSOR_TEXT: shape = GLFW_IBEAM_CURSOR; break;
            case GLUT_CURSOR_CROSSHAIR: case GLUT_CURSOR_FULL_CROSSHAIR: shape = GLFW_CROSSHAIR_CURSOR; break;
            case GLUT_CURSOR_UP_DOWN: shape = GLFW_VRESIZE_CURSOR; break;
            case GLUT_CURSOR_LEFT_RIGHT: shape = GLFW_HRESIZE_CURSOR; break;
            case GLUT_CURSOR_INFO: shape = GLFW_HAND_CURSOR; break;
            default: break;
            }
            if (shape) cursor_ = glfwCreateStandardCursor(shape);
            glfwSetCursor(window_, cursor_);
            glfwSetInputMode(window_, GLFW_CURSOR, c.cursor == GLUT_CURSOR_NONE ? GLFW_CURSOR_HIDDEN : GLFW_CURSOR_NORMAL);
        }
        if (c.warp) glfwSetCursorPos(window_, c.warp_x, c.warp_y);
        c = WindowChange();
    }

private:
    // One pass: the reshape and display the window needs. False once the
    // window was closed (its close callback has then run).
    bool step(Callbacks &cb, bool &redisplay, bool *displayed) {
        cb_ = &cb;
        menus_->hooks = cb.menus;
        menus_->collect();
        redisplay_ = &redisplay;
        if (!shown_) {
            shown_ = true;
            resized_ = true;
            if (cb.visibility) cb.visibility(GLUT_VISIBLE);
        }
        if (glfwWindowShouldClose(window_)) {
            if (!closed_ && cb.close) cb.close();
            closed_ = true;
            return false;
        }
        if (resized_) {
            resized_ = false;
            int w = 0, h = 0;
            size(&w, &h);
            if (cb.reshape)
                cb.reshape(w, h);
            else
                gl.Viewport(0, 0, w, h);
            redisplay = true;
        }
        if (redisplay) {
            redisplay = false;
            cb.display();
            *displayed = true;
        }
        return true;
    }
    void wait(Callbacks &cb) {
        if (cb.idle) {
            glfwPollEvents();
            cb.idle();
        } else {
            // Wake at least every 10 ms so that glutTimerFunc timers fire.
            glfwWaitEventsTimeout(0.01);
        }
    }
    static GlfwBackend *self(GLFWwindow *w) {
        return static_cast<GlfwBackend *>(glfwGetWindowUserPointer(w));
    }
    void cursor(int *x, int *y) const {
        double cx = 0, cy = 0;
        glfwGetCursorPos(window_, &cx, &cy);
        *x = static_cast<int>(cx);
        *y = static_cast<int>(cy);
    }
    void set_modifiers(int mods) {
        modifiers_ = ((mods & GLFW_MOD_SHIFT) ? GLUT_ACTIVE_SHIFT : 0) |
                     ((mods & GLFW_MOD_CONTROL) ? GLUT_ACTIVE_CTRL : 0) |
                     ((mods & GLFW_MOD_ALT) ? GLUT_ACTIVE_ALT : 0);
    }
    void keyboard(unsigned char key) {
        int x, y;
        cursor(&x, &y);
        if (cb_ && cb_->keyboard) cb_->keyboard(key, x, y);
    }

    // Keys that produce no character reach GLUT as glutSpecialFunc keys, or
    // as their ASCII control code (Esc 27, Enter 13, Tab 9, Backspace 8, Delete 127).
    // GLUT's special key for a GLFW key, or -1.
    static int special_key(int key) {
        switch (key) {
        case GLFW_KEY_LEFT: return GLUT_KEY_LEFT;
        case GLFW_KEY_RIGHT: return GLUT_KEY_RIGHT;
        case GLFW_KEY_UP: return GLUT_KEY_UP;
        case GLFW_KEY_DOWN: return GLUT_KEY_DOWN;
        case GLFW_KEY_PAGE_UP: return GLUT_KEY_PAGE_UP;
        case GLFW_KEY_PAGE_DOWN: return GLUT_KEY_PAGE_DOWN;
        case GLFW_KEY_HOME: return GLUT_KEY_HOME;
        case GLFW_KEY_END: return GLUT_KEY_END;
        case GLFW_KEY_INSERT: return GLUT_KEY_INSERT;
        default: return key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12 ? GLUT_KEY_F1 + (key - GLFW_KEY_F1) : -1;
        }
    }
    // The ASCII control code of a key that types no character, or -1.
    static int control_code(int key) {
        switch (key) {
        case GLFW_KEY_ESCAPE: return 27;
        case GLFW_KEY_ENTER: return 13;
        case GLFW_KEY_TAB: return 9;
        case GLFW_KEY_BACKSPACE: return 8;
        case GLFW_KEY_DELETE: return 127;
        default: return -1;
        }
    }

    // Keys that produce no character reach GLUT as glutSpecialFunc keys, or
    // as their ASCII control code (Esc 27, Enter 13, Tab 9, Backspace 8,
    // Delete 127). A key's release reaches glutKeyboardUpFunc or
    // glutSpecialUpFunc with what its press gave. Esc ends the program only
    // when the program has no keyboard callback (else the program decides).
    static void on_key(GLFWwindow *w, int key, int, int action, int mods) {
        GlfwBackend *b = self(w);
        if (!b->cb_) return;
        b->set_modifiers(mods);
        // F1 opens and closes the parameter panel; while it is open its
        // keys are the panel's, and no key (nor its release) reaches the program.
        if (key == GLFW_KEY_F1 || panel_open() || b->panel_keys_.count(key)) {
            if (action == GLFW_RELEASE) {
                b->panel_keys_.erase(key);
                return;
            }
            b->panel_keys_.insert(key);
            switch (key) {
            case GLFW_KEY_F1: if (action == GLFW_PRESS) panel_key(PanelKey::Toggle); break;
            case GLFW_KEY_ESCAPE: panel_key(PanelKey::Close); break;
            case GLFW_KEY_UP: panel_key(PanelKey::Up); break;
            case GLFW_KEY_DOWN: panel_key(PanelKey::Down); break;
            case GLFW_KEY_LEFT: panel_key(PanelKey::Left); break;
            case GLFW_KEY_RIGHT: panel_key(PanelKey::Right); break;
            case GLFW_KEY_R: if (action == GLFW_PRESS) panel_key(PanelKey::Reset); break;
            case GLFW_KEY_P: if (action == GLFW_PRESS) panel_key(PanelKey::Print); break;
            default: break;
            }
            return;
        }
        b->repeat_ = action == GLFW_REPEAT;
        if (b->repeat_ && b->cb_->ignore_key_repeat) return;
        int x, y;
        b->cursor(&x, &y);
        const int code = control_code(key), special = special_key(key);
        if (action == GLFW_RELEASE) {
            int typed = code;
            if (typed < 0) {
                auto it = b->typed_.find(key);
                if (it != b->typed_.end()) typed = it->second;
            }
            if (typed >= 0 && b->cb_->keyboard_up) b->cb_->keyboard_up(static_cast<unsigned char>(typed), x, y);
            if (special >= 0 && b->cb_->special_up) b->cb_->special_up(special, x, y);
            return;
        }
        b->last_key_ = key;
        if (b->menus_->open()) {  // keys close an open menu (Esc) or wait for it
            if (key == GLFW_KEY_ESCAPE) b->menus_->close();
            return;
        }
        if (code >= 0) {
            if (b->cb_->keyboard) b->keyboard(static_cast<unsigned char>(code));
            else if (code == 27) glfwSetWindowShouldClose(w, GLFW_TRUE);  // Esc ends a program that has no keys
            return;
        }
        if (special >= 0 && b->cb_->special) b->cb_->special(special, x, y);
    }
    static void on_char(GLFWwindow *w, unsigned int codepoint) {
        GlfwBackend *b = self(w);
        if (codepoint >= 256) return;
        if (panel_open() || !b->panel_keys_.empty()) return;  // the panel's key typed it
        if (b->repeat_ && b->cb_ && b->cb_->ignore_key_repeat) return;
        if (b->menus_->open()) return;
        b->typed_[b->last_key_] = static_cast<int>(codepoint);  // for its release
        b->keyboard(static_cast<unsigned char>(codepoint));
    }
    static void on_scroll(GLFWwindow *w, double, double dy) {
        GlfwBackend *b = self(w);
        if (!b->cb_ || dy == 0) return;
        int x, y;
        b->cursor(&x, &y);
        const int direction = dy > 0 ? 1 : -1;
        for (int k = 0; k < static_cast<int>(std::abs(dy) + 0.5); k++) {
            if (b->cb_->mouse_wheel) {
                b->cb_->mouse_wheel(0, direction, x, y);
            } else if (b->cb_->mouse) {  // freeglut: the wheel is buttons 3 (up) and 4 (down)
                b->cb_->mouse(direction > 0 ? 3 : 4, GLUT_DOWN, x, y);
                b->cb_->mouse(direction > 0 ? 3 : 4, GLUT_UP, x, y);
            }
        }
    }
    static void on_enter(GLFWwindow *w, int entered) {
        GlfwBackend *b = self(w);
        if (b->cb_ && b->cb_->entry) b->cb_->entry(entered ? GLUT_ENTERED : GLUT_LEFT);
    }
    static void on_iconify(GLFWwindow *w, int iconified) {
        GlfwBackend *b = self(w);
        if (b->cb_ && b->cb_->visibility) b->cb_->visibility(iconified ? GLUT_NOT_VISIBLE : GLUT_VISIBLE);
    }
    static void on_mouse_button(GLFWwindow *w, int button, int action, int mods) {
        GlfwBackend *b = self(w);
        b->set_modifiers(mods);
        const int glut_button = button == GLFW_MOUSE_BUTTON_LEFT     ? GLUT_LEFT_BUTTON
                                : button == GLFW_MOUSE_BUTTON_MIDDLE ? GLUT_MIDDLE_BUTTON
                                : button == GLFW_MOUSE_BUTTON_RIGHT  ? GLUT_RIGHT_BUTTON
                                                                     : button;
        b->buttons_down_ += action == GLFW_PRESS ? 1 : -1;
        if (b->buttons_down_ < 0) b->buttons_down_ = 0;
        // An open menu takes every button; a button with a menu attached
        // opens it instead of reaching glutMouseFunc.
        int x, y;
        b->cursor(&x, &y);
        if (b->menus_->open()) {
            int wx = 0, wy = 0;
            glfwGetWindowPos(w, &wx, &wy);
            b->menus_->button(action == GLFW_PRESS, wx + x, wy + y);
            return;
        }
        const int menu = b->cb_ && b->cb_->menus.attached ? b->cb_->menus.attached(glut_button) : 0;
        if (action == GLFW_PRESS && menu) {
            b->menus_->show(menu, x, y);
            return;
        }
        if (b->cb_ && b->cb_->mouse) {
            b->cb_->mouse(glut_button, action == GLFW_PRESS ? GLUT_DOWN : GLUT_UP, x, y);
        }
    }
    static void on_cursor(GLFWwindow *w, double x, double y) {
        GlfwBackend *b = self(w);
        if (b->menus_->open()) {  // a held button's motion reaches the window it was pressed in
            int wx = 0, wy = 0;
            glfwGetWindowPos(w, &wx, &wy);
            b->menus_->pointer(wx + x, wy + y);
            return;
        }
        if (!b->cb_) return;
        if (b->buttons_down_ > 0 && b->cb_->motion) b->cb_->motion(static_cast<int>(x), static_cast<int>(y));
        if (b->buttons_down_ == 0 && b->cb_->passive_motion)
            b->cb_->passive_motion(static_cast<int>(x), static_cast<int>(y));
    }

    GLFWwindow *window_ = nullptr;
    std::unique_ptr<MenuPopups> menus_;
    Callbacks *cb_ = nullptr;
    bool *redisplay_ = nullptr;
    bool resized_ = false;
    int buttons_down_ = 0;
    int modifiers_ = 0;
    bool shown_ = false, closed_ = false, repeat_ = false;
    int last_key_ = 0;
    std::map<int, int> typed_;  // GLFW key -> the character its press typed
    std::set<int> panel_keys_;  // keys pressed for the parameter panel, not yet released
    GLFWcursor *cursor_ = nullptr;
    int saved_x_ = 0, saved_y_ = 0, saved_w_ = 0, saved_h_ = 0;  // before full screen
};

}  // namespace

std::unique_ptr<Backend> make_glfw_backend() { return std::make_unique<GlfwBackend>(); }

bool display_reachable() {
    const char *x = std::getenv("DISPLAY");
    const char *wl = std::getenv("WAYLAND_DISPLAY");
    if (!(x && *x) && !(wl && *wl)) return false;
    if (!init_glfw()) return false;
    glfwTerminate();
    return true;
}

}  // namespace ll
