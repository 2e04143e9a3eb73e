#!/usr/bin/env bash
# bench --smoke writes accuracy.{md,csv,svg}; the CSV has the documented
# columns and every time and error is finite (times > 0, errors >= 0).
# $1 = phongview binary, $2 = repository root.
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "bench_smoke: $*" >&2; exit 1; }

"$bin" bench --smoke --out "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr" || {
  cat "$tmp/stderr" >&2; fail "bench --smoke exited with $?"; }
for f in accuracy.md accuracy.csv accuracy.svg; do
  [ -s "$tmp/out/$f" ] || fail "missing or empty $f"
done
grep -q '^# What accuracy costs' "$tmp/stdout" || fail "the table was not printed"
grep -q '<svg' "$tmp/out/accuracy.svg" && grep -q '</svg>' "$tmp/out/accuracy.svg" || fail "accuracy.svg is not an SVG"
grep -q '<circle' "$tmp/out/accuracy.svg" || fail "accuracy.svg has no points"

header='part,config,input,samples,time_ns,time_lo_ns,time_hi_ns,err_median,err_p99,err_max,err_rms,err_rms_float,err_unit,share_above_1,wrong_orientation,nan_count,dominated,note'
[ "$(head -n1 "$tmp/out/accuracy.csv")" = "$header" ] || fail "CSV header differs from the documented columns"

awk -F, -v cols=18 '
  function num(s) { return s ~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/ }
  NR == 1 { next }
  NF != cols { print "row " NR ": " NF " fields"; bad = 1; next }
  $1 != "normals" && $1 != "shading" && $1 != "visibility" && $1 != "shadows" { print "row " NR ": part " $1; bad = 1 }
  { parts[$1]++ }
  !num($4) || $4 <= 0 { print "row " NR ": samples " $4; bad = 1 }
  { for (i = 5; i <= 7; i++) if (!num($i) || $i <= 0) { print "row " NR ": time column " i " = " $i; bad = 1 } }
  { for (i = 8; i <= 12; i++) if (!num($i) || $i < 0) { print "row " NR ": error column " i " = " $i; bad = 1 } }
  $5 < $6 || $5 > $7 { print "row " NR ": median time outside its spread"; bad = 1 }
  $13 != "rad" && $13 != "levels" { print "row " NR ": unit " $13; bad = 1 }
  !num($14) || $14 < 0 || $14 > 1 { print "row " NR ": share " $14; bad = 1 }
  !num($15) || !num($16) || ($17 != 0 && $17 != 1) { print "row " NR ": counts"; bad = 1 }
  $1 == "visibility" && $2 == "float32 reversed" && $14 != 0 { print "row " NR ": reverse-Z drew a wrong face"; bad = 1 }
  $1 == "visibility" && $2 == "fixed24 classic" && $3 == "gap 1e-4 at d=10000" && $14 == 0 {
    print "row " NR ": 24-bit classic resolved a gap it cannot"; bad = 1 }
  END {
    if (parts["visibility"] < 21) { print "fewer than 21 visibility rows"; bad = 1 }
    if (parts["normals"] < 5) { print "fewer than 5 normals rows"; bad = 1 }
    if (parts["shading"] < 6) { print "fewer than 6 shading rows"; bad = 1 }
    if (parts["shadows"] < 2) { print "fewer than 2 shadows rows (exact and a map)"; bad = 1 }
    exit bad
  }' "$tmp/out/accuracy.csv" >&2 || fail "accuracy.csv has bad rows"
echo "bench_smoke: ok"
