#!/usr/bin/env bash
# Installs what phongview needs, builds it and runs the whole test suite through
# CTest: unit, offscreen render (OSMesa and EGL), GUI, CLI and the window test
# under Xvfb; then the sanitizer and fuzzing runs. Exits non-zero on any
# failure and on any test that did not run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/check-format.sh
scripts/build.sh
scripts/check-layers.sh

log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
(cd build && ctest --output-on-failure --timeout 300 -j"$(nproc)") 2>&1 | tee "$log" || status=$?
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
    "$extra"
  fi
done
echo "phongview: all tests passed"
