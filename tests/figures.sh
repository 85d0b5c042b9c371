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
"$build/bin/lightlab-diff" "$src/docs/contact-sheet.png" "$work/a/contact-sheet.png"
