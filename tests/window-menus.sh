#!/usr/bin/env bash
# ctest window.menus: GLUT's pop-up menus in a real window (--backend glfw
# under Xvfb), driven by xdotool as a student's hand would:
#   1. right button held, dragged to the second entry and released: Green;
#   2. a right click opens the menu and leaves it open; resting on
#      "Shininess" opens its submenu beside it; a left click on its second
#      entry chooses 20 (from menu 1, the submenu);
#   3. a middle click and a click on its one entry: the light menu, whose
#      callback renames its entry with glutChangeToMenuEntry;
#   4. Esc closes an open menu without a choice.
# glutMenuStatusFunc's lines and the screen's pixels (the menu's grey, the
# highlighted entry's blue) are checked too.
#   tests/window-menus.sh BIN_DIR WORK_DIR   (run under xvfb-run)
set -euo pipefail
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
# The programs' stderr must not depend on the runner's environment: a
# runtime directory of the test's own (mode 0700, as XDG asks), and no
# Wayland display, so every window is an X11 window under this Xvfb.
export XDG_RUNTIME_DIR="$work/xdg-runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"
unset WAYLAND_DISPLAY
# --quiet: the menu's "light off" leaves GL_LIGHTING on with no light, which
# lightlab warns of; this test is about the menus, whose own lines must be alone.
"$bin/menu-lab" --backend glfw --quiet >"$work/menus.txt" 2>"$work/stderr.txt" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
win=$(timeout 20 xdotool search --sync --name "^menu lab" | head -1)
eval "$(xdotool getwindowgeometry --shell "$win")"  # X, Y: the window on the screen
step() { "$@"; sleep 0.4; }
step xdotool mousemove --window "$win" 100 100
step xdotool mousedown 3
step xdotool mousemove --window "$win" 110 140
step xdotool mouseup 3
step xdotool mousemove --window "$win" 60 60
step xdotool click 3
step xdotool mousemove --window "$win" 80 140
step xdotool mousemove --window "$win" 82 141
step xdotool mousemove --window "$win" 200 141
step xdotool mousemove --window "$win" 200 175
# Entries are 26 pixels high (Helvetica 18 and a border of 2 above and
# below), so (200, 175) is on the submenu's second entry, highlighted; the
# main menu's "Red" entry at (70, 75) is grey.
pixels=$("$bin/xshot" "$work/submenu.png" $((X + 200)) $((Y + 175)) $((X + 150)) $((Y + 75)))
step xdotool click 1
step xdotool mousemove --window "$win" 150 150
step xdotool click 2
step xdotool mousemove --window "$win" 160 160
step xdotool click 1
step xdotool mousemove --window "$win" 250 250
step xdotool click 3
step xdotool key Escape
kill $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
trap - EXIT
fail=0
expect() {  # expect "what" "lines..." : these lines, in this order, are the program's output
  if [ "$(cat "$work/menus.txt")" = "$2" ]; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi
}
expect "menus chosen, in order, with glutMenuStatusFunc around each" "menus 1 2 3
menu status in use at 100 100
menu status not in use at 100 100
menu 2 value 2
menu status in use at 60 60
menu status not in use at 60 60
menu 1 value 20
menu status in use at 150 150
menu status not in use at 150 150
menu 3 value 1
menu status in use at 250 250
menu status not in use at 250 250"
read -r _ _ hr hg hb <<<"$(sed -n 1p <<<"$pixels")"
read -r _ _ gr gg gb <<<"$(sed -n 2p <<<"$pixels")"
# 0.45 * 255 = 114.75 and 0.70 * 255 = 178.5: the 8-bit values GL may round to.
if [ "$hr" -eq 0 ] && [ "$hg" -eq 0 ] && [ "$hb" -ge 114 ] && [ "$hb" -le 115 ]; then
  echo "ok: the highlighted submenu entry is dark blue ($hr $hg $hb)"
else echo "FAIL: the highlighted entry is ($hr $hg $hb), not (0 0 115)"; fail=1; fi
if [ "$gr" -ge 178 ] && [ "$gr" -le 179 ] && [ "$gg" = "$gr" ] && [ "$gb" = "$gr" ]; then
  echo "ok: the menu's other entries are grey ($gr $gg $gb)"
else echo "FAIL: the menu's entry is ($gr $gg $gb), not grey 178"; fail=1; fi
if [ -s "$work/stderr.txt" ]; then echo "FAIL: the program wrote on stderr:"; cat "$work/stderr.txt"; fail=1; fi
if [ "$fail" -ne 0 ]; then echo "--- output:"; cat "$work/menus.txt"; echo "--- screen: $work/submenu.png"; fi
exit $fail
