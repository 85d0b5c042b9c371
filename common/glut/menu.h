// GLUT's pop-up menus (menu.cpp), as a window backend sees them.
#pragma once

#include "backends/backend.h"

namespace ll {

// GLUT's pop-up menus, kept by menu.cpp; a window backend opens them
// through the MenuHooks (backends/backend.h) GLUT fills with these.
// The menu attached to GLUT `button` (GLUT_LEFT_BUTTON...), or 0.
int menu_attached(int button);
// Menu `id` as it is now, or nullptr when there is no such menu.
const MenuView *menu_view(int id);
// A menu opened (true) or all closed, at window position (x, y): runs
// glutMenuStatusFunc and glutMenuStateFunc.
void menu_in_use(bool in_use, int x, int y);
// The user chose an entry of menu `id`: its callback runs with `value`,
// with `id` the current menu.
void menu_choose(int id, int value);

}  // namespace ll
