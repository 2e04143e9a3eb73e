#!/usr/bin/env bash
# render's single frame above the analysis limit (200k faces) uploads its mesh
# consuming; its --stats faces, triangles and bounds-dependent depth report are
# those of the same render keeping the CPU mesh (the edges overlay keeps it),
# for float-exact binary PLY positions and for decimal OBJ ones.
source "$(dirname "$0")/common.bash"

# A 318 x 318 grid of vertices, two triangles per cell: 2 * 317 * 317 = 200978 faces.
python3 - "$tmp" <<'PYEOF'
import struct, sys
n = 318
pts = [(0.3 + 0.01 * i, -0.2 + 0.013 * j, 0.1 * ((i * 7 + j) % 5) / 5) for j in range(n) for i in range(n)]
tris = []
for j in range(n - 1):
    for i in range(n - 1):
        a = j * n + i
        tris += [(a, a + 1, a + n + 1), (a, a + n + 1, a + n)]
with open(sys.argv[1] + "/grid.ply", "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
             "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
             % (len(pts), len(tris))).encode())
    f.write(b"".join(struct.pack("<3f", *p) for p in pts))
    f.write(b"".join(struct.pack("<B3i", 3, *t) for t in tris))
with open(sys.argv[1] + "/grid.obj", "w") as f:
    f.write("".join("v %r %r %r\n" % p for p in pts))
    f.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris))
PYEOF

for mesh in grid.ply grid.obj; do
  "$PV" render "$tmp/$mesh" -o "$tmp/a.png" --size 64x48 --stats >"$tmp/consumed.json" 2>"$tmp/err"
  check "$mesh: the consuming render exits 0" [ $? -eq 0 ]
  "$PV" render "$tmp/$mesh" -o "$tmp/b.png" --size 64x48 --stats --set render.edges.show=true >"$tmp/kept.json" 2>"$tmp/err"
  check "$mesh: the render keeping its mesh exits 0" [ $? -eq 0 ]
  check "$mesh: faces, triangles and the depth report agree" python3 -c "
import json, sys
a, b = (json.load(open(sys.argv[k])) for k in (1, 2))
assert a['faces'] == a['triangles'] == 200978, (a['faces'], a['triangles'])
assert b['faces'] == b['triangles'] == 200978
for k in ('nearest', 'farthest', 'nearest_resolution', 'farthest_resolution', 'summary'):
    assert a['depth'][k] == b['depth'][k], (k, a['depth'][k], b['depth'][k])
assert a['depth']['nearest'] > 0
assert a['cull_reason'] == b['cull_reason'] and a['depth_test'] == b['depth_test']
" "$tmp/consumed.json" "$tmp/kept.json"
done
exit $fail
