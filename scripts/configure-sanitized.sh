#!/usr/bin/env bash
# Configures the sanitized tree that scripts/sanitize.sh and scripts/fuzz.sh
# share (build-asan/, or $1): clang with ASan + UBSan everywhere, the tests,
# and the libFuzzer targets (their code under test gets coverage too). One
# tree instead of two saves the second compile of the GL-free layers; the
# libraries are compiled as a unity build (several sources to a compiler run:
# 3.5 minutes on 2 cores instead of 6), the Release tree file by file, so both
# ways stay compiling.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-asan}
# A tree configured before with another compiler (GCC) starts afresh.
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++-14$' "$build/CMakeCache.txt"; then
  rm -rf "$build"
fi
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPHONGVIEW_SANITIZE=ON -DPHONGVIEW_FUZZ=ON -DPHONGVIEW_TESTS=ON -DPHONGVIEW_BENCH=OFF -DPHONGVIEW_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" "-DCMAKE_C_FLAGS=-O1" -DPHONGVIEW_WERROR=ON > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
