#!/usr/bin/env bash
# ctest docs.architecture: the layer rules docs/ARCHITECTURE.md states, read
# from the code, so that the page stays true.
#   tests/architecture.sh SOURCE_DIR
set -euo pipefail
src=$1
cd "$src"
fail=0
# Each quoted include of a layer resolves inside that layer or below it:
# gl/ within gl/ (and its generated list); reference/ within reference/ or gl/.
generated="gl_entry_points.h gl_enum_names.h"
check_layer() {  # check_layer DIR ALLOWED_DIRS...
  local dir=$1 f inc ok d n=0
  shift
  for f in "$dir"/*.cpp "$dir"/*.h "$dir"/*.inc; do
    [ -e "$f" ] || continue
    while IFS= read -r inc; do
      n=$((n + 1))
      ok=0
      for g in $generated; do [ "$inc" = "$g" ] && ok=1; done
      for d in "$@"; do [ -e "$d/$inc" ] && ok=1; done
      case "$inc" in ../*) ok=0 ;; esac  # no path out of the layer, even to a layer it may use
      if [ "$ok" = 0 ]; then echo "FAIL: $f includes \"$inc\", outside $*"; fail=1; fi
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  done
  echo "ok: $dir: $n quoted includes, each of $*"
}
check_layer gl gl
check_layer reference reference gl
# The reference keeps no process state but GL's current context: no
# namespace-scope variable named g_... other than it.
if globals=$(grep -nE '^[A-Za-z][A-Za-z0-9_:<>*, ]* \**g_[a-z_]+ *(=|;|\[|\{)' reference/*.cpp reference/*.h |
             grep -v 'g_current_context'); then
  echo "FAIL: process state in reference/ (docs/ARCHITECTURE.md: the context holds it):"; echo "$globals"; fail=1
else
  echo "ok: reference/ has no process state but g_current_context"
fi
# Every top-level folder with a CMakeLists.txt is in the page's layer picture.
picture=$(sed -n '/^## The layers/,/^The rules/p' docs/ARCHITECTURE.md)
for d in */CMakeLists.txt; do
  d=${d%/CMakeLists.txt}
  if ! printf '%s\n' "$picture" | grep -q "^$d/"; then
    echo "FAIL: $d/ is not in docs/ARCHITECTURE.md's layers"; fail=1
  fi
done
echo "ok: every top-level folder of the build is in the layers"
exit $fail
