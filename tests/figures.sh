#!/usr/bin/env bash
# ctest docs.contact-sheet: ci/render-figures run twice, into two different
# folders, gives byte-identical files (the nine figures and the contact
# sheet), and the contact sheet is the README's picture, pixel for pixel.
#   tests/figures.sh SOURCE_DIR BUILD_DIR
# Regenerate the picture with: ci/render-figures && cp figures/contact-sheet.png docs/
set -euo pipefail
src=$1 build=$2
work=$build/test-output/figures
rm -rf "$work"
mkdir -p "$work"
"$src/ci/render-figures" "$build" "$work/a"
"$src/ci/render-figures" "$build" "$work/other-folder"
files=0
for f in "$work/a"/*; do
  name=$(basename "$f")
  cmp "$f" "$work/other-folder/$name" || { echo "FAIL: $name differs between two runs"; exit 1; }
  files=$((files + 1))
done
expected=$(( $(grep -c . "$build/demos.txt") + 1 ))
[ "$files" -eq "$expected" ] || { echo "FAIL: $files files in $work/a, expected $expected"; ls -a "$work/a"; exit 1; }
echo "ok: $files files byte-identical in two folders"
# The picture was rendered on Mesa 22.3 (Debian 12): there it must be the
# same pixels. Another Mesa release's llvmpipe rounds a few pixels otherwise
# by its own arithmetic (Mesa 26.2: 1 pixel by 1 LSB, measured), which is
# Mesa's change, not the programs': at most 1 LSB there.
mesa=$("$build/bin/$(head -1 "$build/demos.txt")" --backend egl --info --size 1x1 --output "$work/info.png" 2>&1 |
       sed -n 's/.*GL_VERSION: .*Mesa \([0-9]*\.[0-9]*\).*/\1/p')
rm -f "$work/info.png"
if [ "$mesa" = 22.3 ]; then
  "$build/bin/lightlab-diff" "$src/docs/contact-sheet.png" "$work/a/contact-sheet.png"
else
  echo "Mesa $mesa, not 22.3 (where the README's picture was made): at most 1 LSB"
  "$build/bin/lightlab-diff" "$src/docs/contact-sheet.png" "$work/a/contact-sheet.png" --fail 1
fi
