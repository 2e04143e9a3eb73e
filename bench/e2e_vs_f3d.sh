#!/usr/bin/env bash
# End to end against f3d: a generated UV sphere OBJ (1M and 10k triangles)
# rendered to a 1280x720 PNG by `phongview render` and by f3d, alternating,
# RUNS times each; prints medians of wall time and peak RSS, and the ratios.
# Usage: bench/e2e_vs_f3d.sh [PHONGVIEW_BINARY] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pv=${1:-$here/../build-perf/phongview}
runs=${2:-5}
[ -x "$pv" ] || { echo "no phongview binary at $pv (build it first)" >&2; exit 1; }
if ! command -v f3d > /dev/null; then  # a benchmark-only tool, not a dependency
  apt-get install -y f3d > /dev/null
fi
work=$(mktemp -d)
xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT

# One X server for every f3d run, started before the timing (f3d needs a display).
display=77
while [ -e "/tmp/.X$display-lock" ]; do display=$((display + 1)); done
Xvfb ":$display" -screen 0 1920x1080x24 -nolisten tcp > /dev/null 2>&1 &
xvfb_pid=$!
export DISPLAY=":$display"
sleep 1

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

# Runs "$@" under /usr/bin/time, appending "wall_s rss_kib" to the file $1.
timed() {
  local out=$1
  shift
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" > /dev/null 2>&1
  cat "$work/t" >> "$out"
}

for tris in 1000000 10000; do
  obj="$work/sphere_$tris.obj"
  python3 "$here/make_sphere_obj.py" "$tris" "$obj"
  : > "$work/pv_$tris"
  : > "$work/f3d_$tris"
  cat "$obj" > /dev/null  # both read it from the page cache
  for ((i = 0; i < runs; ++i)); do
    timed "$work/pv_$tris" "$pv" render "$obj" -o "$work/pv.png" --size 1280x720
    timed "$work/f3d_$tris" f3d --output="$work/f3d.png" --resolution=1280,720 "$obj"
  done
  pv_s=$(cut -d' ' -f1 "$work/pv_$tris" | median)
  pv_kb=$(cut -d' ' -f2 "$work/pv_$tris" | median)
  f3d_s=$(cut -d' ' -f1 "$work/f3d_$tris" | median)
  f3d_kb=$(cut -d' ' -f2 "$work/f3d_$tris" | median)
  awk -v n="$tris" -v ps="$pv_s" -v pk="$pv_kb" -v fs="$f3d_s" -v fk="$f3d_kb" -v r="$runs" 'BEGIN {
    printf "%8d triangles, median of %d alternating runs: phongview %.3f s %.0f MiB | f3d %.3f s %.0f MiB | ",
           n, r, ps, pk / 1024, fs, fk / 1024
    printf "f3d/phongview wall %.2fx, phongview/f3d peak RSS %.2f\n", fs / ps, pk / fk }'
done
