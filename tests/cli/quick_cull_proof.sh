#!/usr/bin/env bash
# render's single frame above 200k faces proves culling with the quick
# closed-surface check: a closed outward sphere is culled, and its image is
# the one drawn unculled (the same sphere beside two small triangles that are
# out of sight and open, which stop culling); the sphere with one face missing
# or turned inside out is not culled, with the reason. The frames are 400x300
# (120,000 pixels): the proof runs up to 2 faces a pixel; on a 96x64 frame
# (6,144 pixels) it is not attempted.
source "$(dirname "$0")/common.bash"

# A UV sphere of radius 1, 250 rings of 402 points between the poles: 2 * 402 * 250 = 201000 triangles.
python3 - "$tmp" <<'PYEOF'
import math, struct, sys
rings, slices = 250, 402
pts = [(0.0, 0.0, 1.0)]
for i in range(1, rings + 1):
    th = math.pi * i / (rings + 1)
    for j in range(slices):
        ph = 2 * math.pi * j / slices
        pts.append((math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)))
pts.append((0.0, 0.0, -1.0))
south = len(pts) - 1
ring = lambda i, j: 1 + (i - 1) * slices + j % slices
tris = [(0, ring(1, j), ring(1, j + 1)) for j in range(slices)]  # counter-clockwise seen from outside
for i in range(1, rings):
    for j in range(slices):
        a, b, c, d = ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)
        tris += [(a, b, c), (a, c, d)]
tris += [(south, ring(rings, j + 1), ring(rings, j)) for j in range(slices)]
assert len(tris) == 201000
def write(name, faces):
    with open(sys.argv[1] + "/" + name, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                 "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(pts), len(faces))).encode())
        f.write(b"".join(struct.pack("<3f", *p) for p in pts))
        f.write(b"".join(struct.pack("<B3i", 3, *t) for t in faces))
write("closed.ply", tris)
write("open.ply", tris[:1000] + tris[1001:])
write("inward.ply", [(a, c, b) for a, b, c in tris])
PYEOF
camera='"camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_deg": 45, "near": 0.5, "far": 50}'
light='"lights": [{"position": [2, 2, 5], "ambient": 0.2, "diffuse": 1, "specular": 1}]'
echo "{\"version\": 1, $camera, $light, \"objects\": [{\"mesh\": \"closed.ply\"}]}" >"$tmp/alone.json"
# Behind the camera and behind the sphere, symmetric in z: the scene's centre stays the sphere's.
echo "{\"version\": 1, $camera, $light, \"objects\": [{\"mesh\": \"closed.ply\"},
  {\"name\": \"specks\", \"polygons\": [[[0, 0, 20], [0.01, 0, 20], [0, 0.01, 20]],
                                      [[0, 0, -20], [0.01, 0, -20], [0, 0.01, -20]]]}]}" >"$tmp/specks.json"

"$PV" render "$tmp/alone.json" -o "$tmp/culled.png" --size 400x300 --stats >"$tmp/culled.json" 2>"$tmp/err"
check "the closed sphere renders" [ $? -eq 0 ]
"$PV" render "$tmp/specks.json" -o "$tmp/unculled.png" --size 400x300 --stats >"$tmp/unculled.json" 2>"$tmp/err"
check "the sphere beside the specks renders" [ $? -eq 0 ]
check "the closed sphere is culled on the quick proof, the one beside open specks is not" python3 -c "
import json, sys
a, b = (json.load(open(sys.argv[k])) for k in (1, 2))
assert a['triangles'] == 201000, a['triangles']
assert a['cull_back_faces'] is True, a['cull_reason']
assert 'closed, consistently oriented and outward' in a['cull_reason'], a['cull_reason']
assert a['timings_ms']['analysis'] > 0
assert b['cull_back_faces'] is False
assert b['cull_reason'].startswith('object 1 (specks) is not proven closed and outward'), b['cull_reason']
skipped = {s['effect']: s['reason'] for s in a['skipped']}
assert skipped['coincident-faces'].startswith('not checked'), skipped['coincident-faces']
" "$tmp/culled.json" "$tmp/unculled.json"
check "culling leaves the image as it is drawn unculled" cmp -s "$tmp/culled.png" "$tmp/unculled.png"

for mesh in open inward; do
  "$PV" render "$tmp/$mesh.ply" -o "$tmp/$mesh.png" --size 400x300 --stats >"$tmp/$mesh.json" 2>"$tmp/err"
  check "$mesh: renders" [ $? -eq 0 ]
done
check "the open and the inward sphere are not culled, each with its reason" python3 -c "
import json, sys
o, i = (json.load(open(sys.argv[k])) for k in (1, 2))
assert o['cull_back_faces'] is False and i['cull_back_faces'] is False
assert 'is open, inconsistently oriented or not manifold at vertex' in o['cull_reason'], o['cull_reason']
assert 'enclosing no positive volume' in i['cull_reason'], i['cull_reason']
" "$tmp/open.json" "$tmp/inward.json"

# 201,000 faces on 6,144 pixels: more than 2 a pixel.
"$PV" render "$tmp/alone.json" -o "$tmp/small_culled.png" --size 96x64 --stats >"$tmp/small.json" 2>"$tmp/err"
check "the small frame renders" [ $? -eq 0 ]
check "on a small frame the quick proof is not attempted" python3 -c "
import json, sys
a = json.load(open(sys.argv[1]))
assert a['cull_back_faces'] is False, a['cull_reason']
assert a['cull_reason'].startswith('not attempted'), a['cull_reason']
assert a['timings_ms']['analysis'] == 0, a['timings_ms']['analysis']
assert a['not_sent']['back_faces'] == 0 and a['not_sent']['no_pixel_centre'] > 0, a['not_sent']
" "$tmp/small.json"
exit $fail
