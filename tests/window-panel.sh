#!/usr/bin/env bash
# ctest window.panel: the parameter panel (F1) in a real window (--backend
# glfw under Xvfb), driven by xdotool, the window read back with xshot:
#   1. materials: F1 opens the panel; Down, Right raises GL_LIGHT0's ambient
#      green by one step; Up, Up wraps to the last row (GL_LIGHT0) and Left
#      turns the light off; P prints the --set line; F1 closes the panel.
#      The window then equals the headless (osmesa, or egl) render of the printed
#      line, pixel for pixel; F1, R, F1 restores the first image byte for byte.
#   2. flat-smooth: with the panel open, `s` is the panel's (the image stays
#      flat); closed, `s` is the program's (smooth, as --set
#      GL_SHADE_MODEL=GL_SMOOTH renders headless).
#   tests/window-panel.sh BIN_DIR WORK_DIR   (run under xvfb-run)
set -euo pipefail
bin=$1 work=$2
# The headless render: osmesa where this build has it, else egl.
headless=osmesa
grep -qw osmesa "$bin/../backends.txt" 2>/dev/null || headless=egl
rm -rf "$work" && mkdir -p "$work"
# The programs' stderr must not depend on the runner's environment: a
# runtime directory of the test's own (mode 0700, as XDG asks), and no
# Wayland display, so every window is an X11 window under this Xvfb.
export XDG_RUNTIME_DIR="$work/xdg-runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"
unset WAYLAND_DISPLAY
fail=0
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null || true' EXIT
open_window() {  # open_window PROGRAM TITLE: starts it; sets pid, win, X, Y, WIDTH, HEIGHT
  "$bin/$1" --backend glfw >"$work/$1.out" 2>"$work/$1.err" &
  pid=$!
  win=$(timeout 20 xdotool search --sync --name "^$2" | head -1)
  eval "$(xdotool getwindowgeometry --shell "$win")"
  sleep 1
}
keys() { xdotool key --window "$win" "$@"; sleep 0.6; }
shot() { "$bin/xshot" --crop "$X" "$Y" "$WIDTH" "$HEIGHT" "$work/$1.png"; }
same() {  # same WHAT A B: the two images have the same pixels
  if "$bin/lightlab-diff" "$work/$2.png" "$work/$3.png" >"$work/$2-$3.diff"; then echo "ok: $1"
  else echo "FAIL: $1 ($work/$2.png, $work/$3.png):"; cat "$work/$2-$3.diff"; fail=1; fi
}
differ() {
  if "$bin/lightlab-diff" "$work/$2.png" "$work/$3.png" >/dev/null; then echo "FAIL: $1: nothing changed"; fail=1
  else echo "ok: $1"; fi
}

open_window materials "3D"
shot start
keys F1
shot open
differ "F1 draws the panel over the scene" start open
keys Down Right
keys Up Up Left
keys p
keys F1
shot changed
kill $pid; wait $pid 2>/dev/null || true
line=$(cat "$work/materials.out")
expected="materials --set GL_LIGHT0.GL_AMBIENT=0,0.05,0,1 --set GL_LIGHT0=off"
if [ "$line" = "$expected" ]; then echo "ok: P printed: $line"
else echo "FAIL: P printed '$line', not '$expected'"; fail=1; fi
"$bin/materials" --backend "$headless" --size "${WIDTH}x$HEIGHT" --output "$work/start-headless.png"
read -ra sets <<<"${line#materials }"
"$bin/materials" --backend "$headless" --size "${WIDTH}x$HEIGHT" --quiet "${sets[@]}" --output "$work/changed-headless.png"
same "the window before the panel is the headless image" start start-headless
same "the changed window is the headless render of the printed --set line" changed changed-headless
differ "the panel changed the image" start changed

open_window materials "3D"
keys F1 Down Right Up Up Left F1
keys F1 r F1
shot reset
kill $pid; wait $pid 2>/dev/null || true
same "R restores the first image" start reset
# The warning about GL_LIGHTING without a light is the TA's, for the light
# the panel turned off; nothing else may be on stderr.
if grep -v "GL_LIGHTING is enabled with no light enabled" "$work/materials.err"; then
  echo "FAIL: materials wrote on stderr"; fail=1; fi

open_window flat-smooth "3D"
shot flat
keys F1 s F1
shot panel-s
keys s
shot smooth
kill $pid; wait $pid 2>/dev/null || true
pid=
"$bin/flat-smooth" --backend "$headless" --size "${WIDTH}x$HEIGHT" --set GL_SHADE_MODEL=GL_SMOOTH --output "$work/smooth-headless.png"
same "s with the panel open is the panel's, not the program's" flat panel-s
same "s with the panel closed is the program's: smooth" smooth smooth-headless
if [ -s "$work/flat-smooth.err" ]; then echo "FAIL: flat-smooth wrote on stderr:"; cat "$work/flat-smooth.err"; fail=1; fi
exit $fail
