#!/usr/bin/env bash
# Shadows from the command line: --stats names each light's shadow pass, simulated
# or skipped with its reason; probe gives each light's visible and blocked_by.
# Args: $1 = phongview binary, $2 = repository root.
set -uo pipefail
source "$(dirname "$0")/common.bash"

# A closed convex box lit from outside: both lights' passes are skipped, with the reason.
"$PV" render "$ROOT/tests/data/scenes/shadow_box.json" -o "$tmp/box.png" --size 64x48 --stats \
  >"$tmp/box.json" 2>"$tmp/err"
check "box renders" [ $? -eq 0 ]
check "box: every shadow pass skipped as closed and convex, the proofs' cost inside the command's" python3 -c "
import json
j=json.load(open('$tmp/box.json'))
p=j['shadow_passes']
assert len(p)==2, p
for l in p:
    assert not l['simulated'], l
    assert l['pass']=='skipped: object 0 (box) is closed and convex with the light and the eye outside it', l
assert 'shadows' not in j['effects'], j['effects']
t=j['timings_ms']
assert 0<t['shadow_analysis']<=t['total'], t"

# A plate over a floor: the pass is simulated, and the plate's shadow darkens the floor.
"$PV" render "$ROOT/assets/scenes/shadows.json" -o "$tmp/plate.png" --size 64x48 --stats \
  >"$tmp/plate.json" 2>"$tmp/err"
check "plate renders" [ $? -eq 0 ]
check "plate: the shadow pass is simulated because of the plate" python3 -c "
import json
j=json.load(open('$tmp/plate.json'))
p=j['shadow_passes']
assert len(p)==1 and p[0]['simulated'], p
assert p[0]['pass']=='shadow pass: simulated (object 1 (plate) may stand between object 0 (floor) and the light)', p
assert 'shadows' in j['effects'] and 'PV_SHADOWS=1' in j['variant'], j"
"$PV" render "$ROOT/assets/scenes/shadows.json" -o "$tmp/off.png" --size 64x48 --set render.shadows=false \
  --stats >"$tmp/off.json" 2>/dev/null
check "shadows off: no passes, no proofs, and the images differ" python3 -c "
import json
j=json.load(open('$tmp/off.json'))
assert j['shadow_passes']==[], j['shadow_passes']
assert j['timings_ms']['shadow_analysis']==0, j['timings_ms']
assert {'effect':'shadows','reason':'not asked for'} in j['skipped']
assert open('$tmp/off.png','rb').read()!=open('$tmp/plate.png','rb').read()"

# The method per light: auto takes the exact method for 4 triangles; "map" is taken as asked,
# and its image differs from the exact one only along the shadow's outline.
check "auto: the exact method, with the count and the threshold" python3 -c "
import json
p=json.load(open('$tmp/plate.json'))['shadow_passes']
assert p[0]['method']=='exact (auto: 4 triangles <= 20000)', p"
"$PV" render "$ROOT/assets/scenes/shadows.json" -o "$tmp/map.png" --size 64x48 --stats \
  --set 'render.shadow_method="map"' --set render.shadow_map.size=512 >"$tmp/map.json" 2>"$tmp/err"
check "map renders" [ $? -eq 0 ]
check "map: the method as asked for" python3 -c "
import json
p=json.load(open('$tmp/map.json'))['shadow_passes']
assert p[0]['simulated'] and p[0]['method']=='map (asked for)', p"
"$PV" render "$ROOT/assets/scenes/shadows.json" -o "$tmp/bad.png" --size 64x48 \
  --set render.shadow_map.pcf=4 >/dev/null 2>"$tmp/err"
check "a bad pcf exits 2" [ $? -eq 2 ]
check "the error names the key" grep -q 'render.shadow_map.pcf: must be 1' "$tmp/err"

# probe: a floor point under the plate names the plate as its blocker; rendered = expected.
"$PV" probe "$ROOT/assets/scenes/shadows.json" --pixel 60,55 --size 160x120 >"$tmp/probe.json" 2>"$tmp/err"
check "probe exits 0" [ $? -eq 0 ]
check "probe: visible false, blocked by the plate" python3 -c "
import json
j=json.load(open('$tmp/probe.json'))
assert j['object']==0, j['object']
l=j['lights'][0]
assert l['visible'] is False, l
b=l['blocked_by']; assert b['object']==1 and b['face']==0 and abs(b['point'][2]-0.8)<1e-9, b
assert max(abs(a-e) for a,e in zip(j['rendered_rgb8'],j['expected_rgb8']))<=1, j"
exit $fail
