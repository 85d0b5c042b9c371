// GLUT's pop-up menus in the glfw backend: each open menu (and each open
// submenu) is a small undecorated window of its own at the pointer, drawn
// with lightlab's GL table and GLUT's bitmap fonts in its own context, as
// freeglut draws its menus in windows of their own.
//
// How it behaves, as freeglut's menus do: pressing an attached button opens
// the menu at the pointer; releasing it over an entry chooses the entry; a
// release where the menu opened (a click) leaves it open until the next
// click, on an entry or elsewhere (which closes it); resting on a submenu
// entry opens the submenu beside it; Esc closes everything.
#pragma once

#include <GLFW/glfw3.h>

#include "backend.h"

#include <vector>

namespace ll {

class MenuPopups {
public:
    explicit MenuPopups(GLFWwindow *main) : main_(main) {}
    ~MenuPopups();
    bool open() const { return !levels_.empty(); }
    // Opens menu `id` at window position (x, y) of the main window.
    void show(int id, int x, int y);
    // The pointer at a screen position: highlights, opens and closes submenus.
    void pointer(double sx, double sy);
    // A button pressed or released at a screen position.
    void button(bool press, double sx, double sy);
    // Closes every level (the menus are no longer in use).
    void close();
    // Destroys the windows of closed levels; call it outside GLFW's callbacks.
    void collect();
    // GLUT's menus, as the loop's Callbacks give them.
    MenuHooks hooks;

private:
    struct Level {
        int menu;
        GLFWwindow *window;
        int x, y, w, h;      // screen rectangle
        int highlight = -1;  // entry index, or -1
    };
    void open_level(int menu, int sx, int sy);
    void retire_last();
    void draw(const Level &l);
    int level_at(double sx, double sy) const;  // deepest level containing the point, or -1
    int entry_at(const Level &l, double sy) const;
    static void on_cursor(GLFWwindow *w, double x, double y);
    static void on_button(GLFWwindow *w, int button, int action, int mods);
    static void on_refresh(GLFWwindow *w);

    GLFWwindow *main_;
    std::vector<Level> levels_;
    std::vector<GLFWwindow *> retired_;
    int opened_x_ = 0, opened_y_ = 0;  // the main window position it opened at
    double press_sx_ = 0, press_sy_ = 0;
    bool moved_ = false;
};

}  // namespace ll
