#!/usr/bin/env bash
# Installs what phongview needs, builds it (Release, into build/) and starts it
# on the built-in default scene. Without a display it renders offscreen instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec ./build/phongview "$@"
