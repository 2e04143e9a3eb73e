#!/bin/bash
# phongview normals: JSON for the cube and the concave L; bad input exits 2 with one line.
set -u
bin=$1; root=$2; d=$root/tests/data/meshes; fail=0
check() { if ! eval "$1"; then echo "FAIL: $1"; fail=1; fi; }
out=$("$bin" normals "$d/cube.obj" --json 2>/dev/null)
check '[ $? -eq 0 ]'
# Hand-derived: the six outward unit normals of the cube, in file order.
check 'python3 -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"faces\"]==6; assert j[\"normals\"]==[[0,0,-1],[0,0,1],[0,-1,0],[0,1,0],[-1,0,0],[1,0,0]], j[\"normals\"]; assert j[\"degenerate\"]==[] and j[\"concave\"]==[] and j[\"non_planar\"]==[]; assert j[\"inconsistent_edges\"]==0 and j[\"components\"]==1" "$out"'
out=$("$bin" normals "$d/concave_l.ply" --json)
check 'python3 -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"normals\"]==[[0,0,1]] and j[\"concave\"]==[0]" "$out"'
# The chain as inline polygons: one component sharing CD and EF; reversing CDEF
# makes those two edges inconsistent (hand count: 12 polygon edges, 2 shared).
out=$("$bin" normals "$root/assets/scenes/chain.json" --json)
check 'python3 -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"components\"]==1 and j[\"inconsistent_edges\"]==0 and j[\"boundary_edges\"]==8, j" "$out"'
tmpd=$(mktemp -d); trap 'rm -rf "$tmpd"' EXIT
python3 - "$root/assets/scenes/chain.json" "$tmpd/flipped.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["objects"][0]["polygons"][1].reverse()
json.dump(s, open(sys.argv[2], "w"))
PY
out=$("$bin" normals "$tmpd/flipped.json" --json)
check 'python3 -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"components\"]==1 and j[\"inconsistent_edges\"]==2, j" "$out"'
# Bad input: exit 2 and exactly one line on stderr.
for f in "$d/points_only.obj" "$d/lines_only.obj" "$d/missing.obj"; do
  err=$("$bin" normals "$f" --json 2>&1 >/dev/null); rc=$?
  check "[ $rc -eq 2 ]"
  check "[ -n \"\$err\" ] && [ \$(printf '%s\n' \"\$err\" | wc -l) -eq 1 ]"
  check "[[ \"$err\" == 'phongview: error: '* ]]"
done
"$bin" normals "$d/cube.off" >/dev/null || { echo "FAIL: summary"; fail=1; }
exit $fail
