#!/usr/bin/env bash
# Installs what phongview needs, builds it and runs the whole test suite through
# CTest: unit, offscreen render (OSMesa and EGL), GUI, CLI, the Python module's
# tests (pytest) and the window test under Xvfb; then the sanitizer and fuzzing runs. Exits non-zero on any
# failure and on any test that did not run.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage's wall time, so a slow run says where its time went.
stage() {
  local start=$SECONDS
  "$@"
  echo "phongview: $1 took $((SECONDS - start)) s"
}
stage scripts/install-deps.sh
stage scripts/check-format.sh
stage scripts/build.sh
stage scripts/check-layers.sh

log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
start=$SECONDS
(cd build && ctest --output-on-failure --timeout 300 -j"$(nproc)") 2>&1 | tee "$log" || status=$?
echo "phongview: ctest took $((SECONDS - start)) s"
if grep -qE "\*\*\*Not Run|\*\*\*Skipped|Skipped \*\*\*|No tests were found" "$log"; then
  echo "phongview: some tests did not run (see above)" >&2
  status=1
fi
if ! grep -qE "tests passed|tests failed" "$log"; then
  echo "phongview: ctest ran no test" >&2
  status=1
fi
[ "$status" -eq 0 ] || exit "$status"

for extra in scripts/sanitize.sh scripts/fuzz.sh; do
  if [ -x "$extra" ]; then
    echo "== $extra"
    stage "$extra"
  fi
done
echo "phongview: all tests passed"
