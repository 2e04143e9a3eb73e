#!/bin/bash
# phongview sweep: sheet size and layout, tiles equal to single renders (within
# 1 level), brightness that follows I_d = m_d*l_d*cos(N,L), geometry uploaded
# once for parameter sweeps, labels drawn, bad --vary exits 2 with one line.
set -u
bin=$1; root=$2; fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if ! eval "$1"; then echo "FAIL: $1"; fail=1; fi; }
chain=$root/assets/scenes/chain.json
export PYTHONPATH=$root/tests/cli PYTHONDONTWRITEBYTECODE=1  # nothing written into the source tree

# One axis: four values of m_d (a number is a grey colour) in 64x48 tiles.
out=$("$bin" sweep "$chain" --vary objects[0].material.diffuse=0:1:4 -o "$tmp/md.png" --size 64x48)
check '[ $? -eq 0 ]'
echo "$out" > "$tmp/md.json"
"$bin" render "$chain" --set objects[0].material.diffuse=0.33333333333333331 --size 64x48 -o "$tmp/single.png" 2>/dev/null
python3 - "$tmp" <<'PY' || { echo "FAIL: one-axis sheet"; fail=1; }
import json, sys, png_rgb
d = sys.argv[1]; j = json.load(open(d + '/md.json')); band = j['label_height']
assert j['columns'] == 4 and j['rows'] == 1 and j['tile'] == [64, 48], j
assert j['uploads'] == 1, 'a material sweep reuses the uploaded geometry'
assert j['axes'][0]['values'] == [0, 1 / 3, 2 / 3, 1], j['axes']
assert j['labels'] == ['diffuse=0', 'diffuse=0.3333', 'diffuse=0.6667', 'diffuse=1'], j['labels']
sheet = png_rgb.read(d + '/md.png')
assert sheet[:2] == (4 * 64, 48 + band) and j['size'] == [4 * 64, 48 + band], sheet[:2]
# Tile 1 is the single render of m_d = 1/3, pixel for pixel within 1 level.
single = png_rgb.read(d + '/single.png')
worst = max(abs(png_rgb.pixel(sheet, 64 + x, y)[k] - png_rgb.pixel(single, x, y)[k])
            for y in range(48) for x in range(64) for k in range(3))
assert worst <= 1, 'tile 1 differs from the single render by %d levels' % worst
# The middle face at the tile centre: I = I_a + m_d*l_d*cos + I_s grows linearly
# in m_d, so the red channel rises in equal steps (while below saturation).
red = [png_rgb.pixel(sheet, 64 * t + 32, 24)[0] for t in range(4)]
assert red[0] < red[1] < red[2] <= red[3], red
steps = [b - a for a, b in zip(red, red[1:]) if b < 255]
assert max(steps) - min(steps) <= 2, ('equal steps expected', red)
# The label strip holds text: light pixels on the dark band.
assert any(max(png_rgb.pixel(sheet, x, 48 + y)) > 150 for x in range(64) for y in range(band)), 'no label'
PY

# Two axes: a 3 x 2 grid (shininess along x, log-spaced; specular along y).
out=$("$bin" sweep "$chain" --vary objects[0].material.shininess=1:1000:3:log --vary lights[0].specular=0:1:2 \
      -o "$tmp/grid.png" --size 40x30)
check '[ $? -eq 0 ]'
python3 - "$tmp/grid.png" "$out" <<'PY' || { echo "FAIL: grid"; fail=1; }
import json, math, sys, png_rgb
j = json.loads(sys.argv[2]); band = j['label_height']
assert j['columns'] == 3 and j['rows'] == 2 and len(j['labels']) == 6, j
v = j['axes'][0]['values']
assert abs(v[1] - math.sqrt(1000)) < 1e-9 and v[0] == 1 and v[2] == 1000 and j['axes'][0]['log'], v
assert png_rgb.read(sys.argv[1])[:2] == (120, 2 * (30 + band))
assert j['labels'][0] == 'shininess=1 specular=0' and j['labels'][5] == 'shininess=1000 specular=1', j['labels']
PY

# A geometry path uploads for every tile.
out=$("$bin" sweep "$chain" --vary objects[0].transform.scale=1:2:2 -o "$tmp/s.png" --size 32x32)
check '[ "$(python3 -c "import json,sys; print(json.loads(sys.argv[1])[\"uploads\"])" "$out")" = 2 ]'

# Bad --vary: exit 2, one line naming --vary.
for bad in "objects[0].material.shininess" "objects[0].material.shininess=1:2:0" \
           "objects[0].material.shininess=0:10:3:log" "objects[0].material.shininess=a:2" \
           "objects[0].material.nonsense=1:2" "objects[5].material.shininess=1:2"; do
  err=$("$bin" sweep "$chain" --vary "$bad" -o "$tmp/x.png" --size 16x16 2>&1 >/dev/null); rc=$?
  check "[ $rc -eq 2 ]"
  check "[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]"
  check "[[ \"\$err\" == 'phongview: error: '*'--vary'* ]]"
done
err=$("$bin" sweep "$chain" -o "$tmp/x.png" 2>&1 >/dev/null); check "[ $? -eq 2 ]"
exit $fail
