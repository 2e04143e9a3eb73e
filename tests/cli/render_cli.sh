#!/usr/bin/env bash
# phongview render and probe from the command line: outputs, JSON, exit statuses.
# Args: $1 = phongview binary, $2 = repository root.
set -uo pipefail
source "$(dirname "$0")/common.bash"

# A scene file renders on each backend and the PNG has the requested size.
for b in osmesa egl auto; do
  "$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/$b.png" --size 64x48 --backend $b 2>"$tmp/err"
  status=$?
  check "render on $b exits 0" [ $status -eq 0 ]
  [ $status -eq 0 ] || { echo "     exit $status, stderr:"; sed 's/^/     /' "$tmp/err"; }
  check "render on $b writes a 64x48 PNG" python3 -c "
import struct,sys
d=open('$tmp/$b.png','rb').read()
assert d[:8]==b'\x89PNG\r\n\x1a\n'
w,h=struct.unpack('>II',d[16:24]); assert (w,h)==(64,48),(w,h)"
done
check "osmesa and egl images are identical" cmp -s "$tmp/osmesa.png" "$tmp/egl.png"

# --stats prints one JSON object with the documented keys; load, context and
# encode are separate steps of the command, so together they fit in its total.
"$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/s.png" --size 32x32 --stats >"$tmp/stats.json" 2>/dev/null
check "--stats JSON has the documented keys" python3 -c "
import json
j=json.load(open('$tmp/stats.json'))
for k in ('backend','driver','plan','effects','skipped','variant','faces','triangles','timings_ms'): assert k in j,k
assert j['plan']['upload'].startswith('consuming: '), j['plan']
assert j['plan']['analysis'].startswith('full: 3 faces'), j['plan']
assert j['faces']==3 and j['triangles']==6, j
t=j['timings_ms']
assert all(v>=0 for v in t.values()), t
assert t['total']>0 and t['load']+t['context']+t['encode']<=t['total'], t"

# probe prints the documented keys; rendered and expected agree within 1 level.
"$PV" probe "$ROOT/assets/scenes/chain.json" --pixel 64,40 --size 128x96 >"$tmp/probe.json" 2>/dev/null
check "probe JSON has the documented keys and agrees with the render" python3 -c "
import json
j=json.load(open('$tmp/probe.json'))
for k in ('pixel','hit','object','face','point','normal','to_viewer','lights','total','expected_rgb8','rendered_rgb8'): assert k in j,k
assert j['hit'] is True and j['face']==1, j
for k in ('to_light','reflected','cos_nl','cos_vr','ambient','diffuse','specular'): assert k in j['lights'][0],k
assert max(abs(a-b) for a,b in zip(j['expected_rgb8'],j['rendered_rgb8']))<=1, j"

# probe with a spot light, attenuation and Blinn: att, spot and H recomputed here from O, P and E.
"$PV" probe "$ROOT/assets/scenes/chain.json" --pixel 64,40 --size 128x96 --set 'lights[0].type="spot"' \
  --set 'lights[0].direction=[-0.3,-0.4,-1]' --set lights[0].cutoff_deg=60 --set lights[0].spot_exponent=3 \
  --set 'lights[0].attenuation=[0.5,0.1,0.02]' --set 'render.specular_model="blinn"' >"$tmp/probe2.json" 2>/dev/null
check "probe JSON gives type, attenuation, spot and half_vector by the formula" python3 -c "
import json, math
j=json.load(open('$tmp/probe2.json')); s=json.load(open('$ROOT/assets/scenes/chain.json'))
l=j['lights'][0]; P=s['lights'][0]['position']; O=j['point']; E=s['camera']['eye']
sub=lambda a,b:[x-y for x,y in zip(a,b)]; dot=lambda a,b:sum(x*y for x,y in zip(a,b))
unit=lambda a:[x/math.sqrt(dot(a,a)) for x in a]
d=math.sqrt(dot(sub(P,O),sub(P,O))); L=unit(sub(P,O)); V=unit(sub(E,O))
att=1/(0.5+0.1*d+0.02*d*d); sc=dot([-x for x in L],unit([-0.3,-0.4,-1]))
assert l['type']=='spot' and j['specular_model']=='blinn', j
assert abs(l['attenuation']-att)<1e-12 and abs(l['distance']-d)<1e-12, (l, att, d)
assert sc>=math.cos(math.radians(60)) and abs(l['spot']-sc**3)<1e-12, (l, sc)
H=unit([a+b for a,b in zip(L,V)])
assert max(abs(a-b) for a,b in zip(l['half_vector'],H))<1e-12, (l, H)
assert max(abs(a-b) for a,b in zip(j['expected_rgb8'],j['rendered_rgb8']))<=1, j"

# Bad input: exit 2 and one line naming the problem.
"$PV" render "$tmp/missing.json" -o "$tmp/x.png" 2>"$tmp/err"; rc=$?
check "missing file: exit 2" [ $rc -eq 2 ]
check "missing file: one line naming the file" bash -c "$(declare -f one_error_line); one_error_line '$tmp/err' && grep -q missing.json '$tmp/err'"
"$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/x.png" --size 0x10 2>"$tmp/err"; rc=$?
check "bad --size: exit 2, names --size" bash -c "[ $rc -eq 2 ] && grep -q -- '--size' '$tmp/err'"
"$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/x.png" --backend vulkan 2>"$tmp/err"; rc=$?
check "bad --backend: exit 2" bash -c "[ $rc -eq 2 ] && grep -q -- '--backend' '$tmp/err'"
"$PV" render "$ROOT/assets/scenes/chain.json" 2>"$tmp/err"; rc=$?
check "render without -o: exit 2" [ $rc -eq 2 ]
"$PV" probe "$ROOT/assets/scenes/chain.json" --pixel 500,5 --size 64x64 2>"$tmp/err"; rc=$?
check "probe pixel outside the image: exit 2" bash -c "[ $rc -eq 2 ] && grep -q -- '--pixel' '$tmp/err'"
"$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/no/such/dir/x.png" 2>"$tmp/err"; rc=$?
check "unwritable output: exit 2 naming it" bash -c "[ $rc -eq 2 ] && grep -q 'no/such/dir' '$tmp/err'"

# phongview re-executes itself once with huge-page malloc for every command that draws, and for
# a large input file; never with PHONGVIEW_NO_HUGEPAGES=1, nor for a command without GL on a
# small file: the execve calls counted, and the images the same with and without.
execs() {  # execve calls of the command "$@" (strace -f), the first included
  strace -f -qq -e trace=execve -e signal=none -o "$tmp/trace" "$@" >/dev/null 2>&1
  grep -c 'execve(' "$tmp/trace"
}
reexec=2  # the first execve and the re-execution; a sanitizer build (its own allocator) skips it
grep -aq __asan_init "$PV" && reexec=1
check "render re-executes once" [ "$(execs "$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/x.png" --size 16x12)" = $reexec ]
check "PHONGVIEW_NO_HUGEPAGES=1: no re-execution" \
  [ "$(PHONGVIEW_NO_HUGEPAGES=1 execs "$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/x.png" --size 16x12)" = 1 ]
check "normals of a small file: no re-execution" \
  [ "$(execs "$PV" normals "$ROOT/tests/data/meshes/cube.obj")" = 1 ]
"$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/small.png" --size 160x120 2>/dev/null
PHONGVIEW_NO_HUGEPAGES=1 "$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/small_plain.png" --size 160x120 \
  2>/dev/null
check "small scene: same image with and without huge pages" cmp -s "$tmp/small.png" "$tmp/small_plain.png"
python3 "$ROOT/bench/make_sphere_obj.py" 250000 "$tmp/big.obj"
"$PV" render "$tmp/big.obj" -o "$tmp/big.png" --size 160x120 2>/dev/null; rc=$?
PHONGVIEW_NO_HUGEPAGES=1 "$PV" render "$tmp/big.obj" -o "$tmp/big_plain.png" --size 160x120 2>/dev/null
check "large mesh renders (exit $rc)" [ $rc -eq 0 ]
check "normals of a large file re-executes once" [ "$(execs "$PV" normals "$tmp/big.obj")" = $reexec ]
check "large mesh: same image with and without huge pages" cmp -s "$tmp/big.png" "$tmp/big_plain.png"

# No GL context: exit 3, saying what was tried. An EGL loader with no vendor library cannot start.
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$PV" render "$ROOT/assets/scenes/chain.json" -o "$tmp/x.png" \
  --backend egl 2>"$tmp/err"; rc=$?
check "no EGL: exit 3 naming egl" bash -c "[ $rc -eq 3 ] && grep -q 'egl' '$tmp/err'"

exit $fail
