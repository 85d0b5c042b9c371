#!/usr/bin/env bash
# ctest docs.gallery: lightlab-figures into two folders gives byte-identical
# files (PNG, SVG and PDF alike); manifest.json lists 40 figures or more,
# each file there and an image, each drawn one (plots, diagrams, profiles)
# also an SVG document and a whole PDF;
# the gallery (index.html) in headless Chromium loads every image with no
# console message, and its screenshot is kept for a person to look at.
#   tests/gallery.sh BUILD_DIR
set -euo pipefail
build=$1
work=$build/test-output/gallery
rm -rf "$work" && mkdir -p "$work"
fail=0
"$build/bin/lightlab-figures" --out "$work/a" >/dev/null
"$build/bin/lightlab-figures" --out "$work/other-folder" >/dev/null
files=0
for f in "$work/a"/*; do
  name=$(basename "$f")
  if ! cmp -s "$f" "$work/other-folder/$name"; then echo "FAIL: $name differs between two runs"; fail=1; fi
  files=$((files + 1))
done
echo "ok: $files files, two runs compared"
# The manifest: every figure's file exists and reads as an image.
mapfile -t listed < <(grep -o '"file": "[^"]*"' "$work/a/manifest.json" | sed 's/"file": "//; s/"$//')
demos=$(grep -c . "$build/demos.txt")
if [ "${#listed[@]}" -le "$demos" ]; then echo "FAIL: the manifest lists ${#listed[@]} figures, no more than the $demos demos"; fail=1; fi
for f in "${listed[@]}"; do
  if ! "$build/bin/lightlab-diff" "$work/a/$f" "$work/other-folder/$f" >/dev/null; then
    echo "FAIL: $f: not an image lightlab reads, or not the same twice"; fail=1
  fi
done
echo "ok: the manifest lists ${#listed[@]} figures, each an image"
# The lecture has about 55 places for a figure; the gallery has 40 or more.
if [ "${#listed[@]}" -ge 40 ]; then echo "ok: ${#listed[@]} figures, 40 or more"
else echo "FAIL: ${#listed[@]} figures in the manifest, wanted 40 or more"; fail=1; fi
# The drawn figures' vector files (plots, diagrams, profiles), as the
# manifest names them: an SVG document and a whole PDF each.
mapfile -t svgs < <(grep -o '"vector": \["[^"]*\.svg"' "$work/a/manifest.json" | sed 's/"vector": \["//; s/"$//')
for svg in "${svgs[@]}"; do
  f=$work/a/$svg
  grep -q "<svg" "$f" 2>/dev/null || { echo "FAIL: $svg is not an SVG document"; fail=1; }
  pdf=${f%.svg}.pdf
  { head -c 5 "$pdf" | grep -q "%PDF-" && tail -c 7 "$pdf" | grep -q "%%EOF"; } || { echo "FAIL: $pdf is not a whole PDF"; fail=1; }
done
if [ "${#svgs[@]}" -ge 20 ]; then echo "ok: ${#svgs[@]} drawn figures as SVG and PDF"
else echo "FAIL: ${#svgs[@]} drawn figures as SVG and PDF, wanted 20 or more"; fail=1; fi
# No hidden file (a pixel diagram's render, its explanation) stays behind.
if ls -A "$work/a" | grep -q '^\.'; then echo "FAIL: files left behind: $(ls -A "$work/a" | grep '^\.' | tr '\n' ' ')"; fail=1
else echo "ok: nothing left behind"; fi
# In Chromium: the page's own script counts the images that loaded.
export HOME=$work  # Chromium keeps a profile there
loaded=$(timeout 90 chromium --headless=new --no-sandbox --disable-gpu --enable-logging=stderr --v=0 \
           --virtual-time-budget=10000 --dump-dom "file://$work/a/index.html" 2>"$work/chromium.log" |
         grep -o 'data-images="[^"]*"' || true)
if [ "$loaded" = "data-images=\"${#listed[@]} of ${#listed[@]} loaded\"" ]; then echo "ok: Chromium: $loaded"
else echo "FAIL: Chromium: '$loaded', wanted all ${#listed[@]} images loaded"; fail=1; fi
if grep -q "CONSOLE" "$work/chromium.log"; then
  echo "FAIL: the page wrote on the console:"; grep "CONSOLE" "$work/chromium.log"; fail=1
else echo "ok: no console message"; fi
timeout 90 chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,3000 \
  --screenshot="$work/gallery.png" "file://$work/a/index.html" >/dev/null 2>&1 || true
[ -s "$work/gallery.png" ] && echo "ok: screenshot $work/gallery.png" || { echo "FAIL: no screenshot"; fail=1; }
exit $fail
