#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UBSan in build-asan/ (clang, see
# scripts/configure-sanitized.sh: the sanitized tree builds in about 3.5
# minutes on 2 cores) and runs the unit, render, gui and
# cli tests there with leak detection on. Reports from inside Mesa/llvmpipe
# are suppressed by scripts/lsan-mesa.supp (driver libraries only; our code
# is never suppressed).
#   PV_SANITIZE_JOBS   build and ctest parallelism (default 2)
#   PV_SANITIZE_LABELS ctest label regex (default unit|render|gui|cli)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
jobs=${PV_SANITIZE_JOBS:-2}
labels=${PV_SANITIZE_LABELS:-unit|render|gui|cli}

"$root/scripts/configure-sanitized.sh" "$build"
cmake --build "$build" -j"$jobs"  # the fuzz targets too: scripts/fuzz.sh then builds nothing

# intercept_tls_get_addr=0: the sanitizer runtime (seen with GCC 12's) takes a
# dynamic TLS block of a dlopen()ed library (Mesa's driver) for an old-glibc TLS header when its
# address happens to sit at a certain page offset, and LeakSanitizer's
# exit-time tracer then reads a bogus range and dies with SIGSEGV after the
# test has passed ("Tracer caught signal 11"); it depends on the allocation
# layout, so such a run fails every time. Our own code has no dynamic TLS, so
# nothing of ours goes unscanned.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0:intercept_tls_get_addr=0
export LSAN_OPTIONS=suppressions=$root/scripts/lsan-mesa.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" -L "$labels" -j"$jobs" --output-on-failure --timeout 300
