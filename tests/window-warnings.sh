#!/usr/bin/env bash
# ctest window.warnings: the end-of-frame warnings in a real window (--backend
# glfw under Xvfb), as offscreen: a display callback that returns between
# glBegin and glEnd, and one that never swaps, each said once in one line
# while the window keeps running as freeglut's would.
#   tests/window-warnings.sh BIN_DIR WORK_DIR   (run under xvfb-run)
set -euo pipefail
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
# The programs' stderr must not depend on the runner's environment: a
# runtime directory of the test's own (mode 0700, as XDG asks), and no
# Wayland display, so every window is an X11 window under this Xvfb.
export XDG_RUNTIME_DIR="$work/xdg-runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"
unset WAYLAND_DISPLAY
fail=0
run_for_a_second() {  # PROGRAM [ARGS...]: stderr into $work/PROGRAM.err
  local name=$1
  "$bin/$@" --backend glfw >/dev/null 2>"$work/$name.err" &
  local pid=$!
  sleep 1.5
  xdotool search --name . windowsize %@ 65 65 >/dev/null 2>&1 || true  # a resize: more frames
  sleep 0.5
  kill $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
}
expect_once() {  # expect_once FILE TEXT: one line of stderr, holding TEXT
  local lines
  lines=$(wc -l <"$1")
  if [ "$lines" -eq 1 ] && grep -qF "$2" "$1"; then echo "ok: $2"
  else echo "FAIL: wanted one line with '$2' in $1, got:"; cat "$1"; fail=1; fi
}
run_for_a_second missing-glend
expect_once "$work/missing-glend.err" "missing-glend: warning: the display callback returned between glBegin and glEnd (a glEnd is missing?)"
run_for_a_second never-swaps double
expect_once "$work/never-swaps.err" "never-swaps: warning: the display callback returned without glutSwapBuffers: under GLUT_DOUBLE freeglut's window shows none of this frame"
# With no runtime directory at all (as under sudo or in a bare container)
# the program says the same one line and nothing of GLFW's or libwayland's.
(unset XDG_RUNTIME_DIR; run_for_a_second missing-glend)
expect_once "$work/missing-glend.err" "missing-glend: warning: the display callback returned between glBegin and glEnd (a glEnd is missing?)"
exit $fail
