// The glfw backend's pop-up menus (glfw_menu.h says how they behave).
#include "glfw_menu.h"

#include "dispatch/dispatch.h"
#include "backends/backend.h"

#include <algorithm>
#include <cmath>

namespace ll {
namespace {

// freeglut's menu look: grey entries, the highlighted one dark blue with
// white text, a border of 2 pixels around every entry.
constexpr int kBorder = 2;
constexpr int kPadding = 8;    // text from the left and right edges
constexpr int kArrow = 12;     // room for a submenu's arrow
constexpr int kMinWidth = 60;  // an empty menu still shows

int entry_height(const MenuView &v) { return glutBitmapHeight(v.font) + 2 * kBorder; }

int text_width(const MenuView &v, const std::string &s) {
    return glutBitmapLength(v.font, reinterpret_cast<const unsigned char *>(s.c_str()));
}

}  // namespace

void MenuPopups::show(int id, int x, int y) {
    close();
    int wx = 0, wy = 0;
    glfwGetWindowPos(main_, &wx, &wy);
    opened_x_ = x;
    opened_y_ = y;
    press_sx_ = wx + x;
    press_sy_ = wy + y;
    moved_ = false;
    open_level(id, wx + x, wy + y);
    if (open()) hooks.in_use(true, x, y);
}

void MenuPopups::open_level(int menu, int sx, int sy) {
    const MenuView *v = hooks.view(menu);
    if (!v) return;
    Level l{menu, nullptr, sx, sy, kMinWidth, 2 * kBorder};
    for (const MenuEntry &e : v->entries)
        l.w = std::max(l.w, text_width(*v, e.label) + 2 * kPadding + (e.submenu ? kArrow : 0));
    l.h = std::max(l.h, static_cast<int>(v->entries.size()) * entry_height(*v));
    // Keep it on the screen: shift it left or up where it would leave it.
    if (const GLFWvidmode *mode = glfwGetVideoMode(glfwGetPrimaryMonitor())) {
        l.x = std::max(0, std::min(l.x, mode->width - l.w));
        l.y = std::max(0, std::min(l.y, mode->height - l.h));
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_DECORATED, GLFW_FALSE);
    glfwWindowHint(GLFW_FLOATING, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_FOCUS_ON_SHOW, GLFW_FALSE);
    glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
    l.window = glfwCreateWindow(l.w, l.h, "menu", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (!l.window) return;  // no window for it: the menu does not open
    glfwSetWindowUserPointer(l.window, this);
    glfwSetCursorPosCallback(l.window, on_cursor);
    glfwSetMouseButtonCallback(l.window, on_button);
    glfwSetWindowRefreshCallback(l.window, on_refresh);
    glfwSetWindowPos(l.window, l.x, l.y);
    glfwShowWindow(l.window);
    levels_.push_back(l);
    draw(levels_.back());
}

void MenuPopups::close() {
    if (levels_.empty()) return;
    while (!levels_.empty()) retire_last();
    glfwMakeContextCurrent(main_);
    hooks.in_use(false, opened_x_, opened_y_);
}

// GLFW forbids destroying a window from a callback, and menus close from
// callbacks: a closed level's window is hidden now and destroyed by collect().
void MenuPopups::retire_last() {
    glfwHideWindow(levels_.back().window);
    retired_.push_back(levels_.back().window);
    levels_.pop_back();
}

void MenuPopups::collect() {
    for (GLFWwindow *w : retired_) glfwDestroyWindow(w);
    retired_.clear();
}

MenuPopups::~MenuPopups() {
    for (const Level &l : levels_) glfwDestroyWindow(l.window);
    collect();
}

int MenuPopups::level_at(double sx, double sy) const {
    for (int i = static_cast<int>(levels_.size()) - 1; i >= 0; i--) {
        const Level &l = levels_[i];
        if (sx >= l.x && sx < l.x + l.w && sy >= l.y && sy < l.y + l.h) return i;
    }
    return -1;
}

int MenuPopups::entry_at(const Level &l, double sy) const {
    const MenuView *v = hooks.view(l.menu);
    if (!v || v->entries.empty()) return -1;
    const int i = static_cast<int>(std::floor((sy - l.y) / entry_height(*v)));
    return i >= 0 && i < static_cast<int>(v->entries.size()) ? i : -1;
}

void MenuPopups::pointer(double sx, double sy) {
    if (std::abs(sx - press_sx_) > 2 || std::abs(sy - press_sy_) > 2) moved_ = true;
    const int k = level_at(sx, sy);
    if (k < 0) return;  // outside every menu: the open path stays as it is
    Level &l = levels_[k];
    const int e = entry_at(l, sy);
    if (e == l.highlight && static_cast<int>(levels_.size()) > k + 1) return;
    // Close the submenus deeper than this level unless it is the one this
    // entry opens.
    while (static_cast<int>(levels_.size()) > k + 1) retire_last();
    Level &here = levels_[k];
    here.highlight = e;
    draw(here);
    const MenuView *v = hooks.view(here.menu);
    if (v && e >= 0 && v->entries[e].submenu > 0)
        open_level(v->entries[e].submenu, here.x + here.w - kBorder, here.y + e * entry_height(*v));
}

void MenuPopups::button(bool press, double sx, double sy) {
    const int k = level_at(sx, sy);
    if (k < 0) {
        // A press outside closes; so does a release after the pointer moved
        // away from where the menu opened (a drag that ended outside).
        if (press || moved_) close();
        return;
    }
    // A press inside waits for its release; the release of the click that
    // opened the menu (no movement since) leaves it open, as in freeglut:
    // the menu opens under the pointer, on its first entry.
    if (press || !moved_) return;
    const Level &l = levels_[k];
    const int e = entry_at(l, sy);
    const MenuView *v = hooks.view(l.menu);
    if (!v || e < 0 || v->entries[e].submenu != 0) return;  // a submenu entry: it is open beside
    const int menu = l.menu, value = v->entries[e].value;
    close();
    hooks.choose(menu, value);
}

void MenuPopups::draw(const Level &l) {
    const MenuView *v = hooks.view(l.menu);
    if (!v) return;
    glfwMakeContextCurrent(l.window);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(l.window, &fw, &fh);
    gl.Viewport(0, 0, fw, fh);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.Ortho(0, l.w, l.h, 0, -1, 1);  // y down, as the entries are laid out
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.ClearColor(0.70f, 0.70f, 0.70f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    const int eh = entry_height(*v), descent = hooks.font_descent(v->font);
    for (size_t i = 0; i < v->entries.size(); i++) {
        const MenuEntry &e = v->entries[i];
        const int top = static_cast<int>(i) * eh;
        const bool lit = static_cast<int>(i) == l.highlight;
        if (lit) {
            gl.Color3f(0.0f, 0.0f, 0.45f);
            gl.Rectf(0, static_cast<GLfloat>(top), static_cast<GLfloat>(l.w), static_cast<GLfloat>(top + eh));
        }
        const GLfloat ink = lit ? 1.0f : 0.0f;
        gl.Color3f(ink, ink, ink);
        gl.RasterPos2i(kPadding, top + eh - kBorder - descent);
        glutBitmapString(v->font, reinterpret_cast<const unsigned char *>(e.label.c_str()));
        if (e.submenu) {
            const GLfloat x = static_cast<GLfloat>(l.w - kPadding), mid = top + eh / 2.0f;
            gl.Begin(GL_TRIANGLES);
            gl.Vertex2f(x - 6, mid - 4);
            gl.Vertex2f(x, mid);
            gl.Vertex2f(x - 6, mid + 4);
            gl.End();
        }
    }
    gl.Color3f(0.3f, 0.3f, 0.3f);
    gl.Begin(GL_LINE_LOOP);
    gl.Vertex2f(0.5f, 0.5f);
    gl.Vertex2f(l.w - 0.5f, 0.5f);
    gl.Vertex2f(l.w - 0.5f, l.h - 0.5f);
    gl.Vertex2f(0.5f, l.h - 0.5f);
    gl.End();
    glfwSwapBuffers(l.window);
    glfwMakeContextCurrent(main_);
}

// Events on a menu's own window (the pointer is over it and no button is
// held; a held button's events go to the window where it was pressed).
void MenuPopups::on_cursor(GLFWwindow *w, double x, double y) {
    auto *self = static_cast<MenuPopups *>(glfwGetWindowUserPointer(w));
    int wx = 0, wy = 0;
    glfwGetWindowPos(w, &wx, &wy);
    self->pointer(wx + x, wy + y);
}

void MenuPopups::on_button(GLFWwindow *w, int, int action, int) {
    auto *self = static_cast<MenuPopups *>(glfwGetWindowUserPointer(w));
    double x = 0, y = 0;
    int wx = 0, wy = 0;
    glfwGetCursorPos(w, &x, &y);
    glfwGetWindowPos(w, &wx, &wy);
    self->button(action == GLFW_PRESS, wx + x, wy + y);
}

void MenuPopups::on_refresh(GLFWwindow *w) {
    auto *self = static_cast<MenuPopups *>(glfwGetWindowUserPointer(w));
    for (const Level &l : self->levels_)
        if (l.window == w) self->draw(l);
}

}  // namespace ll
