#!/bin/bash
# phongview normals on malformed, truncated, lying-header files: exit 2, one line, no crash.
set -u
bin=$1; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT; fail=0
printf 'OFF\n99999999 99999999 0\n0 0 0\n' > "$tmp/lying.off"
printf 'ply\nformat binary_big_endian 1.0\nelement vertex 2000000000\nproperty double x\nend_header\n\1\2' > "$tmp/lying.ply"
head -c 150 /dev/urandom > "$tmp/random.stl"
printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n' > "$tmp/truncated.stl"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > "$tmp/badindex.obj"
: > "$tmp/empty.obj"
for f in "$tmp"/*; do
  err=$(timeout 10 "$bin" normals "$f" --json 2>&1 >/dev/null); rc=$?
  # Exactly one line: non-empty, no newline inside, in phongview's error form.
  if [ $rc -ne 2 ] || [ -z "$err" ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] ||
     [[ "$err" != "phongview: error: "* ]]; then
    echo "FAIL: $f: rc=$rc: $err"; fail=1
  fi
done
exit $fail
