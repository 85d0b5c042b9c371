#!/usr/bin/env bash
# ctest window.freeglut-events: freeglut's callbacks and window calls in a
# real window (--backend glfw under Xvfb), driven by xdotool as a student's
# hand would: the title the program set, entering the window and moving in it
# (passive motion), a key pressed and released, a special key's release, the
# wheel both ways (glutMouseWheelFunc), then 'q', whose glutDestroyWindow
# runs the close callback and, as the program asked with glutSetOption,
# makes glutMainLoop return.
#   tests/window-events.sh BIN_DIR WORK_DIR   (run under xvfb-run)
set -euo pipefail
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
# The programs' stderr must not depend on the runner's environment: a
# runtime directory of the test's own (mode 0700, as XDG asks), and no
# Wayland display, so every window is an X11 window under this Xvfb.
export XDG_RUNTIME_DIR="$work/xdg-runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"
unset WAYLAND_DISPLAY
"$bin/freeglut-events" --backend glfw >"$work/events.txt" 2>"$work/stderr.txt" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
win=$(timeout 20 xdotool search --sync --name "^freeglut events" | head -1)
title=$(xdotool getwindowname "$win")
step() { "$@"; sleep 0.3; }
step xdotool mousemove --window "$win" 20 20
step xdotool mousemove --window "$win" 30 25
step xdotool key --window "$win" a
step xdotool key --window "$win" Left
step xdotool click --window "$win" 4
step xdotool click --window "$win" 5
# q ends the program, often before xdotool sends the key's release: then
# the window is gone (BadWindow), which is the expected end, not a failure.
xdotool key --window "$win" q 2>/dev/null || true
for _ in $(seq 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then echo "FAIL: the program did not end after q (glutDestroyWindow)"; exit 1; fi
wait $pid && status=0 || status=$?
trap - EXIT
fail=0
check() {  # check "what" "expected line" : the line must be in the events
  if grep -qxF -- "$2" "$work/events.txt"; then echo "ok: $1"; else echo "FAIL: $1: no line '$2'"; fail=1; fi
}
[ "$title" = "freeglut events (renamed)" ] && echo "ok: glutSetWindowTitle: $title" ||
  { echo "FAIL: the window's title is '$title'"; fail=1; }
[ "$status" -eq 0 ] && echo "ok: exit status 0" || { echo "FAIL: exit status $status"; fail=1; }
check "glutVisibilityFunc" "visible"
check "glutEntryFunc" "entered"
check "glutPassiveMotionFunc" "passive motion"
check "glutKeyboardFunc" "key 97 down"
check "glutKeyboardUpFunc" "key 97 up"
check "glutSpecialUpFunc (GLUT_KEY_LEFT)" "special 100 up"
check "glutMouseWheelFunc, up" "wheel 1"
check "glutMouseWheelFunc, down" "wheel -1"
check "glutCloseFunc after glutDestroyWindow" "close"
check "GLUT_ACTION_GLUTMAINLOOP_RETURNS: glutMainLoop returns" "glutMainLoop returned"
if [ "$fail" -ne 0 ]; then echo "--- events:"; cat "$work/events.txt"; echo "--- stderr:"; cat "$work/stderr.txt"; fi
exit $fail
