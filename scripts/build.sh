#!/usr/bin/env bash
# Configures and builds phongview (Release, warnings as errors) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${PHONGVIEW_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DPHONGVIEW_WERROR=ON >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
