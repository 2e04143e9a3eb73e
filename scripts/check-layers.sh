#!/usr/bin/env bash
# Checks the layering of src/ (docs/architecture.md): every #include "dir/..."
# points to the same layer or one the layer graph below lets it reach; glad is included only by
# gl/gl.hpp, and gl/gl.hpp only by sources of gl/ and render/ (no header above
# gl/ pulls GL in); the ui/ headers preprocess without glad. Exits 1 on any breach.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root/src"

# Each layer and the layers it may include directly (docs/architecture.md); the
# same graph as the libraries' links in src/CMakeLists.txt. What a layer may
# reach is this list and everything the listed layers may reach.
declare -A uses=(
  [base]=""
  [geometry]="base"
  [scene]="geometry base"
  [io]="scene"
  [analysis]="scene"
  [lighting]="scene"
  [reference]="lighting"
  [context]="base"
  [gl]="context"
  [render]="gl reference analysis io"
  [ui]="render"
  [viewer]="ui"
  [report]="render"
  [cli]="viewer report"
)
declare -A reach
reach_of() {
  local layer=$1 out="" dep
  for dep in ${uses[$layer]}; do out+=" $dep $(reach_of "$dep")"; done
  echo "$out"
}
for layer in "${!uses[@]}"; do reach[$layer]=" $(reach_of "$layer" | tr -s ' ') "; done

fail=0
for dir in */; do
  dir=${dir%/}
  [ -n "${uses[$dir]+set}" ] || { echo "check-layers: src/$dir is not in the layer graph" >&2; fail=1; continue; }
done

while IFS=: read -r file line text; do
  file=${file#./}
  from=${file%%/*}
  to=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$text")
  [ -n "${uses[$to]+set}" ] && [ -n "${uses[$from]+set}" ] || continue
  if [ "$from" != "$to" ] && [[ "${reach[$from]}" != *" $to "* ]]; then
    echo "check-layers: src/$file:$line: $from includes $to ($text), which the layer graph does not allow" >&2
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

[ "$fail" -eq 0 ] && echo "check-layers: src/ keeps the layer graph; glad stays in gl/"
exit "$fail"
