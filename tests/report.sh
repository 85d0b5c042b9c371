#!/usr/bin/env bash
# ctest docs.report: ci/report makes the conformance report from this run's
# results, and headless Chromium loads it: every image loads (the page counts
# them itself after "load") and the console has no error.
#   tests/report.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
"$src/ci/report" "$build"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$profile" --enable-logging=stderr --v=0
       --virtual-time-budget=5000)
dom=$(chromium "${flags[@]}" --dump-dom "file://$build/report/index.html" 2>"$profile/console.log")
status=$(printf '%s' "$dom" | grep -o 'images: [0-9]* loaded, [0-9]* broken' || true)
echo "chromium: ${status:-no image status in the page}"
case $status in
  "images: 0 loaded"*|"") echo "FAIL: the report's images did not load (or it has none)"; exit 1 ;;
  *", 0 broken") ;;
  *) echo "FAIL: $status"; exit 1 ;;
esac
if grep -i 'CONSOLE' "$profile/console.log" | grep -iq 'error'; then
  echo "FAIL: the page logged an error:"; grep -i 'CONSOLE' "$profile/console.log"; exit 1
fi
rows=$(printf '%s' "$dom" | grep -o '<tr class="[A-Za-z]*">' | wc -l)
echo "ok: $rows rows, every image loaded, no console error"
