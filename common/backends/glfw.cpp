// The glfw backend: a real window (also under Xvfb), GLUT's event loop.
#include "../runtime.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

namespace ll {
namespace {

std::string g_glfw_error;

void on_error(int, const char *description) { g_glfw_error = description ? description : ""; }

class GlfwBackend final : public Backend {
public:
    ~GlfwBackend() override {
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
        glfwSetErrorCallback(on_error);
        if (!glfwInit()) {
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
        fill_gl_table("glfw", [](const char *n) { return reinterpret_cast<void *>(glfwGetProcAddress(n)); });
        GLint max_vp[2] = {0, 0};
        gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
        if (r.width > max_vp[0] || r.height > max_vp[1])
            throw Error(kUsageError, "--size " + std::to_string(r.width) + "x" +
                                         std::to_string(r.height) +
                                         ": larger than the glfw backend allows (at most " +
                                         std::to_string(max_vp[0]) + "x" +
                                         std::to_string(max_vp[1]) + ")");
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
    }

    void run_loop(Callbacks &cb, bool &redisplay, bool &leave,
                  const std::function<bool(bool)> &tick) override {
        cb_ = &cb;
        redisplay_ = &redisplay;
        resized_ = true;
        while (!glfwWindowShouldClose(window_) && !leave) {
            bool displayed = false;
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
                displayed = true;
            }
            if (tick(displayed)) return;
            if (cb.idle) {
                glfwPollEvents();
                cb.idle();
            } else {
                // Wake at least every 10 ms so that glutTimerFunc timers fire.
                glfwWaitEventsTimeout(0.01);
            }
        }
    }

private:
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
    static void on_key(GLFWwindow *w, int key, int, int action, int mods) {
        GlfwBackend *b = self(w);
        if (action == GLFW_RELEASE || !b->cb_) return;
        b->set_modifiers(mods);
        int special = -1;
        switch (key) {
        case GLFW_KEY_ESCAPE:
            b->keyboard(27);
            glfwSetWindowShouldClose(w, GLFW_TRUE);  // Esc ends every lightlab program
            return;
        case GLFW_KEY_ENTER: b->keyboard(13); return;
        case GLFW_KEY_TAB: b->keyboard(9); return;
        case GLFW_KEY_BACKSPACE: b->keyboard(8); return;
        case GLFW_KEY_DELETE: b->keyboard(127); return;
        case GLFW_KEY_LEFT: special = GLUT_KEY_LEFT; break;
        case GLFW_KEY_RIGHT: special = GLUT_KEY_RIGHT; break;
        case GLFW_KEY_UP: special = GLUT_KEY_UP; break;
        case GLFW_KEY_DOWN: special = GLUT_KEY_DOWN; break;
        case GLFW_KEY_PAGE_UP: special = GLUT_KEY_PAGE_UP; break;
        case GLFW_KEY_PAGE_DOWN: special = GLUT_KEY_PAGE_DOWN; break;
        case GLFW_KEY_HOME: special = GLUT_KEY_HOME; break;
        case GLFW_KEY_END: special = GLUT_KEY_END; break;
        case GLFW_KEY_INSERT: special = GLUT_KEY_INSERT; break;
        default:
            if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) special = GLUT_KEY_F1 + (key - GLFW_KEY_F1);
        }
        if (special >= 0 && b->cb_->special) {
            int x, y;
            b->cursor(&x, &y);
            b->cb_->special(special, x, y);
        }
    }
    static void on_char(GLFWwindow *w, unsigned int codepoint) {
        if (codepoint < 256) self(w)->keyboard(static_cast<unsigned char>(codepoint));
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
        if (b->cb_ && b->cb_->mouse) {
            int x, y;
            b->cursor(&x, &y);
            b->cb_->mouse(glut_button, action == GLFW_PRESS ? GLUT_DOWN : GLUT_UP, x, y);
        }
    }
    static void on_cursor(GLFWwindow *w, double x, double y) {
        GlfwBackend *b = self(w);
        if (b->buttons_down_ > 0 && b->cb_ && b->cb_->motion)
            b->cb_->motion(static_cast<int>(x), static_cast<int>(y));
    }

    GLFWwindow *window_ = nullptr;
    Callbacks *cb_ = nullptr;
    bool *redisplay_ = nullptr;
    bool resized_ = false;
    int buttons_down_ = 0;
    int modifiers_ = 0;
};

}  // namespace

std::unique_ptr<Backend> make_glfw_backend() { return std::make_unique<GlfwBackend>(); }

bool display_reachable() {
    const char *x = std::getenv("DISPLAY");
    const char *wl = std::getenv("WAYLAND_DISPLAY");
    if (!(x && *x) && !(wl && *wl)) return false;
    glfwSetErrorCallback(on_error);
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
}

}  // namespace ll
