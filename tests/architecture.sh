#!/usr/bin/env bash
# ctest docs.architecture: the layer rules docs/ARCHITECTURE.md states, read
# from the code, so that the page stays true.
#   tests/architecture.sh SOURCE_DIR [--picture]
set -euo pipefail
src=$1
cd "$src"
fail=0
# The layers, lowest first: each may include the folders before it in this
# list, never one after it, and never by a path out of its own folder
# ("../"). docs/ARCHITECTURE.md's picture is this list with what each layer
# includes, as `tests/architecture.sh SOURCE_DIR --picture` prints it.
layers="gl reference common/base common/dispatch common/image common/teach common/exports common/glu
        common/backends common/glut common/tools"
generated="gl_entry_points.h gl_enum_names.h bitmap_fonts.h stroke_fonts.h"
# layer_of DIR INCLUDE: the layer a quoted include of a file in DIR names.
layer_of() {
  local dir=$1 inc=$2 g
  case "$inc" in ../*) echo "OUTSIDE"; return ;; esac
  for g in $generated; do
    if [ "$inc" = "$g" ]; then
      case "$g" in gl_*) echo gl ;; *) echo "$dir" ;; esac
      return
    fi
  done
  if [ -e "$dir/$inc" ]; then echo "$dir"; return; fi
  if [ -e "gl/$inc" ]; then echo gl; return; fi
  case "$inc" in
    reference/*) [ -e "$inc" ] && { echo reference; return; } ;;
    */*) [ -e "common/$inc" ] && { echo "common/${inc%%/*}"; return; } ;;
  esac
  echo "UNKNOWN"
}
declare -A uses
n=0
for layer in $layers; do
  uses[$layer]=""
  for f in "$layer"/*.cpp "$layer"/*.h "$layer"/*.inc; do
    [ -e "$f" ] || continue
    while IFS= read -r inc; do
      n=$((n + 1))
      to=$(layer_of "$layer" "$inc")
      [ "$to" = "$layer" ] && continue
      ok=0
      for l in $layers; do
        [ "$l" = "$layer" ] && break
        [ "$l" = "$to" ] && ok=1
      done
      if [ "$ok" = 0 ]; then
        echo "FAIL: $f includes \"$inc\" ($to): $layer may include only the layers before it ($layers)"
        fail=1
      fi
      case " ${uses[$layer]} " in *" $to "*) ;; *) uses[$layer]="${uses[$layer]} $to" ;; esac
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  done
done
echo "ok: $n quoted includes in $(echo $layers | wc -w) layers, each of a layer before its own"
# The picture: each layer and the layers it includes, in the list's order.
picture() {
  local layer l out
  for layer in $layers; do
    out=""
    for l in $layers; do
      case " ${uses[$layer]} " in *" $l "*) out="$out${out:+, }$l" ;; esac
    done
    printf '%-17s <- %s\n' "$layer/" "${out:-(no other layer)}"
  done
}
if [ "${2:-}" = "--picture" ]; then picture; exit $fail; fi
# Every folder of common/ with sources is a layer of the list.
for d in common/*/; do
  d=${d%/}
  [ "$d" = common/include ] && continue
  case " $(echo $layers) " in *" $d "*) ;; *) echo "FAIL: $d/ is not in tests/architecture.sh's layers"; fail=1 ;; esac
done
# docs/ARCHITECTURE.md shows the picture as the code has it now.
drawn=$(sed -n '/^<!-- layers: drawn by tests\/architecture.sh --picture -->/,/^```$/p' docs/ARCHITECTURE.md | sed '1,2d;$d')
if [ "$drawn" != "$(picture)" ]; then
  echo "FAIL: docs/ARCHITECTURE.md's picture of the layers is not the code's; the code's is:"
  picture
  echo "(paste it there: tests/architecture.sh . --picture)"
  fail=1
else
  echo "ok: docs/ARCHITECTURE.md's picture of the layers is the code's"
fi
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
