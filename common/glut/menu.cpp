// GLUT's pop-up menus (glutCreateMenu and friends), with freeglut 3.4's
// rules: menus are numbered from 1, the current menu is the one last
// created or set, entries are numbered from 1 in the order added, and a menu
// attached to a mouse button opens on that button instead of the button
// reaching glutMouseFunc.
//
// This file keeps the menus; a window backend opens them (the glfw backend
// in a small window of their own, backends/glfw_menu.cpp). Offscreen there
// is no pointer: the menus are kept, answer every query, and never open.
//
// Where freeglut silently ignores a call that cannot do anything (an entry
// added with no current menu, a menu number that does not exist, an entry
// number out of range), lightlab does what freeglut does and says so in one
// line on stderr, since a student otherwise sees a menu with nothing in it
// and no reason. Changing menus while one is open stops the program, as in
// freeglut ("Menu manipulation not allowed while menus in use").
#include <lightlab/glut.h>

#include "menu.h"
#include "base/errors.h"
#include "glut_state.h"

#include <cstdio>
#include <map>

namespace ll {
namespace {

struct Menu {
    void (*callback)(int) = nullptr;
    MenuView view;
    void *data = nullptr;
};

struct Menus {
    std::map<int, Menu> menus;
    int next_id = 1;
    int current = 0;
    std::map<int, int> attached;  // GLUT button -> menu
    bool in_use = false;
    void (*state)(int) = nullptr;             // glutMenuStateFunc
    void (*status)(int, int, int) = nullptr;  // glutMenuStatusFunc
    std::map<int, void (*)(void)> destroy_callbacks;  // glutMenuDestroyFunc, per menu
};

Menus &m = *new Menus;  // never destroyed, as GLUT's state (state.cpp)

void warn(const std::string &what) {
    std::fprintf(stderr, "%s: %s\n", program_name().c_str(), what.c_str());
}

// The current menu, or nullptr (with a line saying why `function` does nothing).
Menu *current(const char *function) {
    auto it = m.menus.find(m.current);
    if (it != m.menus.end()) return &it->second;
    warn(std::string(function) + ": no current menu, so it does nothing (call glutCreateMenu or glutSetMenu first)");
    return nullptr;
}

void not_in_use(const char *function) {
    if (m.in_use)
        throw Error(kRuntimeFailure, std::string(function) +
                                         ": menu manipulation not allowed while menus in use (freeglut stops here "
                                         "too; change menus in glutMenuStatusFunc's GLUT_MENU_NOT_IN_USE)");
}

// Entry `item` (from 1) of the current menu, or nullptr with a line.
MenuEntry *entry(const char *function, int item) {
    Menu *menu = current(function);
    if (!menu) return nullptr;
    if (item < 1 || item > static_cast<int>(menu->view.entries.size())) {
        warn(std::string(function) + ": menu " + std::to_string(m.current) + " has no entry " +
             std::to_string(item) + " (it has " + std::to_string(menu->view.entries.size()) +
             "; entries are numbered from 1), so it does nothing");
        return nullptr;
    }
    return &menu->view.entries[item - 1];
}

bool submenu_exists(const char *function, int id) {
    if (m.menus.count(id)) return true;
    warn(std::string(function) + ": there is no menu " + std::to_string(id) + ", so it does nothing");
    return false;
}

}  // namespace

int menu_attached(int button) {
    auto it = m.attached.find(button);
    return it == m.attached.end() ? 0 : it->second;
}

const MenuView *menu_view(int id) {
    auto it = m.menus.find(id);
    return it == m.menus.end() ? nullptr : &it->second.view;
}

void menu_in_use(bool in_use, int x, int y) {
    m.in_use = in_use;
    if (m.status) m.status(in_use ? GLUT_MENU_IN_USE : GLUT_MENU_NOT_IN_USE, x, y);
    if (m.state) m.state(in_use ? GLUT_MENU_IN_USE : GLUT_MENU_NOT_IN_USE);
}

void menu_choose(int id, int value) {
    auto it = m.menus.find(id);
    if (it == m.menus.end() || !it->second.callback) return;
    m.current = id;  // glutGetMenu() inside the callback is the menu chosen from
    it->second.callback(value);
}

}  // namespace ll

using namespace ll;

extern "C" {

int glutCreateMenu(void (*callback)(int value)) {
    int id = 0;
    guarded([&] {
        require_init("glutCreateMenu");
        not_in_use("glutCreateMenu");
        id = m.next_id++;
        Menu &menu = m.menus[id];
        menu.callback = callback;
        menu.view.font = GLUT_BITMAP_HELVETICA_18;  // freeglut's menu font
        m.current = id;
    });
    return id;
}

void glutDestroyMenu(int menu) {
    guarded([&] {
        not_in_use("glutDestroyMenu");
        if (!submenu_exists("glutDestroyMenu", menu)) return;
        auto cb = m.destroy_callbacks.find(menu);
        if (cb != m.destroy_callbacks.end()) {
            const int was = m.current;
            m.current = menu;  // glutGetMenu() in the destroy callback is the menu going away
            cb->second();
            m.current = was;
            m.destroy_callbacks.erase(cb);
        }
        m.menus.erase(menu);
        for (auto it = m.attached.begin(); it != m.attached.end();)
            it = it->second == menu ? m.attached.erase(it) : std::next(it);
        // Entries that opened it now open nothing.
        for (auto &other : m.menus)
            for (MenuEntry &e : other.second.view.entries)
                if (e.submenu == menu) e.submenu = -1;
        if (m.current == menu) m.current = 0;
    });
}

int glutGetMenu(void) { return m.menus.count(m.current) ? m.current : 0; }

void glutSetMenu(int menu) {
    guarded([&] {
        if (submenu_exists("glutSetMenu", menu)) m.current = menu;
    });
}

void glutAddMenuEntry(const char *label, int value) {
    guarded([&] {
        not_in_use("glutAddMenuEntry");
        if (Menu *menu = current("glutAddMenuEntry"))
            menu->view.entries.push_back({label ? label : "", value, 0});
    });
}

void glutAddSubMenu(const char *label, int sub) {
    guarded([&] {
        not_in_use("glutAddSubMenu");
        Menu *menu = current("glutAddSubMenu");
        if (menu && submenu_exists("glutAddSubMenu", sub)) menu->view.entries.push_back({label ? label : "", 0, sub});
    });
}

void glutChangeToMenuEntry(int item, const char *label, int value) {
    guarded([&] {
        not_in_use("glutChangeToMenuEntry");
        if (MenuEntry *e = entry("glutChangeToMenuEntry", item)) *e = {label ? label : "", value, 0};
    });
}

void glutChangeToSubMenu(int item, const char *label, int sub) {
    guarded([&] {
        not_in_use("glutChangeToSubMenu");
        MenuEntry *e = entry("glutChangeToSubMenu", item);
        if (e && submenu_exists("glutChangeToSubMenu", sub)) *e = {label ? label : "", 0, sub};
    });
}

void glutRemoveMenuItem(int item) {
    guarded([&] {
        not_in_use("glutRemoveMenuItem");
        if (entry("glutRemoveMenuItem", item)) {
            auto &entries = m.menus[m.current].view.entries;
            entries.erase(entries.begin() + (item - 1));
        }
    });
}

void glutAttachMenu(int button) {
    guarded([&] {
        require_window("glutAttachMenu");
        not_in_use("glutAttachMenu");
        if (button < GLUT_LEFT_BUTTON || button > GLUT_RIGHT_BUTTON) {
            warn("glutAttachMenu(" + std::to_string(button) +
                 "): not GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON, so it does nothing");
            return;
        }
        if (current("glutAttachMenu")) m.attached[button] = m.current;
    });
}

void glutDetachMenu(int button) {
    guarded([&] {
        require_window("glutDetachMenu");
        not_in_use("glutDetachMenu");
        m.attached.erase(button);
    });
}

void glutMenuStateFunc(void (*callback)(int state)) { m.state = callback; }
void glutMenuStatusFunc(void (*callback)(int status, int x, int y)) { m.status = callback; }
// As in freeglut, the destroy callback belongs to the current menu.
void glutMenuDestroyFunc(void (*callback)(void)) {
    if (m.menus.count(m.current)) m.destroy_callbacks[m.current] = callback;
}

void glutSetMenuFont(int menu, void *font) {
    guarded([&] {
        auto it = m.menus.find(menu);
        if (it == m.menus.end()) {
            submenu_exists("glutSetMenuFont", menu);
            return;
        }
        // glutBitmapHeight says in a line when it is not a bitmap font.
        if (glutBitmapHeight(font) > 0) it->second.view.font = font;
    });
}

void *glutGetMenuData(void) {
    auto it = m.menus.find(m.current);
    return it == m.menus.end() ? nullptr : it->second.data;
}

void glutSetMenuData(void *data) {
    auto it = m.menus.find(m.current);
    if (it != m.menus.end()) it->second.data = data;
}

}  // extern "C"
