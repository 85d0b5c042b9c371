// The window's parameter panel (panel.cpp).
#pragma once


namespace ll {

// A window's panel of the program's GL parameters (panel.cpp):
// F1 toggles it; while it is open the window backend gives it the keys
// below and no key to the program.
enum class PanelKey { Toggle, Up, Down, Left, Right, Reset, Print, Close };
bool panel_open();
void panel_key(PanelKey key);
// Drawn over the frame just before it is shown, in state of its own.
void panel_draw(int width, int height);

}  // namespace ll
