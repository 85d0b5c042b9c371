#!/usr/bin/env bash
# ctest reference.alone: the reference library alone (reference-alone, which
# links lightlab_reference and nothing of the runtime) draws the pixels the
# whole build draws on --backend reference (lit-sphere.c, the same scene).
#   tests/reference-alone/check.sh BIN_DIR OUT_DIR
set -euo pipefail
bin=$1
out=$2
rm -rf "$out" && mkdir -p "$out"
# Nothing of the runtime's libraries is linked in (the reference needs the
# C and C++ libraries, libm, and no GL of its own).
if libs=$(ldd "$bin/reference-alone" | grep -Ei 'osmesa|libegl|libgl[.x]|glfw|openimageio|libpng|libx11'); then
  echo "FAIL: reference-alone links a library of the runtime:"; echo "$libs"; exit 1
fi
echo "ok: reference-alone links none of Mesa, GLFW, X11, OpenImageIO, libpng"
# It prints the quirk set its Config drew with; the whole build draws with it too.
set_=$("$bin/reference-alone" "$out/alone.ppm")
"$bin/lit-sphere" --backend reference --reference "$set_" --output "$out/whole.png"
"$bin/lightlab-diff" "$out/alone.ppm" "$out/whole.png"
echo "ok: the library alone and the whole build ($set_) draw the same pixels"
