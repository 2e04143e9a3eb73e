#!/usr/bin/env bash
# render.view and render.terms from the scene file or --set: a false-colour
# render shows the shader's ramp of the CPU's cos(N,L) at the probed pixel, and
# a render without I_s shows I_a + I_d there (both from `phongview probe`).
# Args: $1 = phongview binary, $2 = repository root.
set -uo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
chain="$root/assets/scenes/chain.json"
fail=0
"$bin" probe "$chain" --pixel 64,40 --size 128x96 >"$tmp/probe.json" 2>/dev/null || { echo "FAIL: probe"; fail=1; }
"$bin" render "$chain" --size 128x96 --set 'render.view="cos_nl"' -o "$tmp/cos_nl.png" 2>/dev/null \
  || { echo "FAIL: render with render.view"; fail=1; }
"$bin" render "$chain" --size 128x96 --set 'render.terms.specular=false' -o "$tmp/no_spec.png" 2>/dev/null \
  || { echo "FAIL: render with render.terms"; fail=1; }
PYTHONPATH="$root/tests/cli" python3 - "$tmp" <<'PY' || { echo "FAIL: view and terms pixels"; fail=1; }
import json, sys, png_rgb
d = sys.argv[1]
p = json.load(open(d + '/probe.json'))
assert p['hit'] and p['pixel'] == [64, 40], p
cos = p['lights'][0]['cos_nl']
assert 0 < cos <= 1, cos
# shaders/lit.frag: v >= 0 -> (1, 0.95, 0.6) * min(v, 1); 8-bit = round(255 * c).
want = [round(255 * c * cos) for c in (1.0, 0.95, 0.6)]
got = png_rgb.pixel(png_rgb.read(d + '/cos_nl.png'), 64, 40)
assert max(abs(a - b) for a, b in zip(got, want)) <= 1, ('cos_nl view', got, want, cos)
l = p['lights'][0]
want2 = [round(255 * min(1.0, max(0.0, a + b))) for a, b in zip(l['ambient'], l['diffuse'])]
got2 = png_rgb.pixel(png_rgb.read(d + '/no_spec.png'), 64, 40)
assert max(abs(a - b) for a, b in zip(got2, want2)) <= 1, ('no I_s', got2, want2)
assert any(s > 0.01 for s in l['specular']), 'the pixel should have a highlight to leave out'
PY
err=$("$bin" render "$chain" --size 8x8 --set 'render.view="cos_nv"' -o "$tmp/x.png" 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] && [ -n "$err" ] && grep -q "render.view: expected" <<<"$err" && grep -q "did you mean 'cos_nl'" <<<"$err" \
  || { echo "FAIL: a bad render.view: rc=$rc, '$err'"; fail=1; }
[ "$fail" -eq 0 ] && echo "ok: render.view and render.terms"
exit $fail
