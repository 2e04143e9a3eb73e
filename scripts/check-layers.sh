#!/usr/bin/env bash
# Checks the layering of src/ (docs/architecture.md): every #include "dir/..."
# points to the same layer or one below it; glad is included only by
# gl/gl.hpp, and gl/gl.hpp only by sources of gl/ and render/ (no header above
# gl/ pulls GL in); the ui/ headers preprocess without glad. Exits 1 on any breach.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root/src"

# Lowest first; layers on one line are peers and may not include each other.
order=(geometry scene lighting reference context gl render ui "viewer report" cli)
declare -A rank
for i in "${!order[@]}"; do
  for layer in ${order[$i]}; do rank[$layer]=$i; done
done

fail=0
for dir in */; do
  dir=${dir%/}
  [ -n "${rank[$dir]:-}" ] || { echo "check-layers: src/$dir is not in the layer order" >&2; fail=1; continue; }
done

while IFS=: read -r file line text; do
  file=${file#./}
  from=${file%%/*}
  to=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$text")
  [ -n "${rank[$to]:-}" ] && [ -n "${rank[$from]:-}" ] || continue
  if [ "$from" != "$to" ] && [ "${rank[$to]}" -ge "${rank[$from]}" ]; then
    echo "check-layers: src/$file:$line: $from includes $to ($text), against the layer order" >&2
    fail=1
  fi
done < <(grep -rnE '^#include "[a-z_]+/' --include='*.hpp' --include='*.cpp' .)

while IFS=: read -r file line text; do
  [ "$file" = "./gl/gl.hpp" ] && continue
  echo "check-layers: src/${file#./}:$line includes glad; only gl/gl.hpp may" >&2
  fail=1
done < <(grep -rnE '#include [<"]glad/' . || true)

while IFS=: read -r file line text; do
  f=${file#./}
  case "$f" in
    gl/*|render/*.cpp) ;;
    *) echo "check-layers: src/$f:$line includes gl/gl.hpp; only gl/ and render/*.cpp may" >&2; fail=1 ;;
  esac
done < <(grep -rnE '#include "gl/gl.hpp"' . || true)

# The ui/ headers, preprocessed with every include path the build uses: no glad.
cxx=${CXX:-c++}
incs=(-I. $(pkg-config --cflags imgui glfw3 2>/dev/null))
for h in ui/*.hpp; do
  if ! deps=$("$cxx" -std=c++20 -M "${incs[@]}" -I"$root/build/glad/include" "$h"); then
    echo "check-layers: src/$h does not preprocess on its own" >&2
    fail=1
  elif grep -q 'glad' <<<"$deps"; then
    echo "check-layers: src/$h pulls in glad (g++ -M)" >&2
    fail=1
  fi
done

[ "$fail" -eq 0 ] && echo "check-layers: src/ keeps the layer order; glad stays in gl/"
exit "$fail"
