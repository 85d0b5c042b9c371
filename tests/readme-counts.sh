#!/usr/bin/env bash
# ctest docs.readme-counts: the README's counts, read from what they count,
# so that a demo, figure, plot, diagram or conformance program added or
# taken away cannot leave the README saying otherwise. (The quirk table is
# docs.readme-quirks'.)
#   tests/readme-counts.sh SOURCE_DIR
set -euo pipefail
cd "$1"
fail=0
words=(zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen
       seventeen eighteen nineteen twenty)
# as_word N: "nine" for 9, the number itself past twenty.
as_word() { if [ "$1" -le 20 ]; then echo "${words[$1]}"; else echo "$1"; fi; }
# The README as one line: a sentence may wrap anywhere.
readme=$(tr '\n' ' ' < README.md | tr -s ' ')
# claim WHAT EXPECTED PATTERN...: each PATTERN (a fixed string) is in the README.
claim() {
  local what=$1 expected=$2 pattern
  shift 2
  for pattern in "$@"; do
    if printf '%s' "$readme" | grep -qF -- "$pattern"; then
      echo "ok: README.md says \"$pattern\" ($what: $expected)"
    else
      echo "FAIL: README.md does not say \"$pattern\": $what is $expected; the sentence that counts it needs the new count"
      fail=1
    fi
  done
}

demos=$(grep -cE '^lightlab_add_demo\(' demos/CMakeLists.txt)
figures=$(grep -cE '^\[[a-z0-9-]+\]' demos/figures.txt)
plots=$(grep -cE '^plot *=' demos/figures.txt)
diagrams=$(grep -cE '^diagram *=' demos/figures.txt)
conformance=$(grep -cE '^lightlab_add_conformance\(' tests/CMakeLists.txt)
claim "the lecture's programs (demos/CMakeLists.txt)" "$demos" \
  "$(as_word "$demos") lecture programs" "$(as_word "$demos") demos"
claim "the figures of demos/figures.txt, and with the programs' own" "$figures + $demos" \
  "The list has $figures figures, beside the $demos programs' own: $((figures + demos)) in all"
plot_word=$(as_word "$plots")
claim "the plots and diagrams of demos/figures.txt" "$plots, $diagrams" \
  "${plot_word^} plots and $(as_word "$diagrams") diagrams"
claim "the conformance programs (tests/CMakeLists.txt)" "$conformance" \
  "$conformance conformance programs"
exit $fail
