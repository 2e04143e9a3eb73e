#!/usr/bin/env bash
# Malformed scenes and bad --set against the real binary: exit status 2, one
# line on stderr in the form "phongview: error: FILE[:LINE[:COL]]: ...", and
# the message names the right key or line. $1 = phongview, $2 = repo root.
set -euo pipefail
exec python3 - "$@" <<'PYEOF'
import os, re, stat, subprocess, sys, tempfile

exe, root = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="pv_scene_errors_")
TRI = "[[0,0,0],[1,0,0],[0,1,0]]"
GOOD = '{"objects": [{"polygons": [%s]}], "lights": [{}, {}]}' % TRI

def obj(members):
    return '{"objects": [{"polygons": [%s]}, {%s}]}' % (TRI, members)

# (name, file content (str or bytes), expected text in the message, expected line or None)
CASES = [
    ("shininess", obj('"polygons": [], "material": {"shininess": -3}'),
     "objects[1].material.shininess: must be >= 0, got -3", 1),
    ("typo", obj('"polygons": [], "material": {"shinyness": 3}'), "did you mean 'shininess'?", 1),
    ("top typo", '{\n"lihgts": []}', "lihgts: unknown key (did you mean 'lights'?)", 2),
    ("wrong type", '{"background": "grey"}', "background: expected a colour", 1),
    ("negative colour", '{"lights": [{"diffuse": [1, -0.5, 1]}]}', "lights[0].diffuse[1]: must be >= 0", 1),
    ("colour of 2", '{"background": [1, 1]}', "background: expected a colour", 1),
    ("1e999", '{"background":\n\n 1e999}', "not finite", 3),
    ("NaN", '{"background": NaN}', "syntax error", 1),
    ("Infinity", '{"background": -Infinity}', "syntax error", 1),
    ("polygon of 2", obj('"polygons": [[[0,0,0],[1,0,0]]]'), "objects[1].polygons[0]: a polygon needs at least 3 points", 1),
    ("point of 2", obj('"polygons": [[[0,0,0],[1,0],[0,1,0]]]'), "objects[1].polygons[0][1]: expected [x, y, z]", 1),
    ("point string", obj('"polygons": [[[0,0,0],[1,"a",0],[0,1,0]]]'), "objects[1].polygons[0][1][1]: expected a number", 1),
    ("eye == target", '{"camera": {"eye": [1,1,1], "target": [1,1,1]}}', "camera.target: camera.eye equals camera.target", 1),
    ("up parallel", '{"camera": {"eye": [0,0,5], "up": [0,0,2]}}', "camera.up: ", 1),
    ("fov 180", '{"camera": {"fov_y_deg": 180}}', "camera.fov_y_deg: must be in (0, 180)", 1),
    ("fov -1", '{"camera": {"fov_y_deg": -1}}', "camera.fov_y_deg: must be in (0, 180)", 1),
    ("near 0", '{"camera": {"near": 0}}', "camera.near: must be > 0, got 0", 1),
    ("far <= near", '{"camera": {"near": 2, "far": 2}}', "camera.far: camera.far (2) must be > camera.near (2)", 1),
    ("lights object", '{"lights": {"position": [0,0,0]}}', "lights: expected a list of lights", 1),
    ("too many lights", '{"lights": [%s]}' % ",".join(["{}"] * 9), "lights: has 9 lights; at most 8", 1),
    ("mesh missing", obj('"mesh": "nope/missing.obj"'), "objects[1].mesh: file not found", 1),
    ("mesh is dir", None, "is a directory", 1),  # content written below
    ("mesh wrong type", obj('"mesh": "scene.txt"'), "objects[1].mesh: 'scene.txt' is not a mesh file", 1),
    ("version 3", '{"version": 3}', "version: version 3 is newer than this phongview reads (2)", 1),
    ("scale 0", obj('"polygons": [], "transform": {"scale": 0}'), "objects[1].transform.scale: must be nonzero", 1),
    ("shading", '{"render": {"shading": "phong"}}', "render.shading: expected 'fragment', 'vertex' or 'face'", 1),
    ("msaa 3", '{"render": {"msaa": 3}}', "render.msaa: must be one of 0, 1, 2, 4, 8", 1),
    ("two_sided", '{"render": {"two_sided": "yes"}}', "render.two_sided: expected true or false", 1),
    ("duplicate key", '{"background": 1,\n  "background": 2}', "background: duplicate key 'background'", 2),
    ("truncated", '{"objects": [\n  {"polygons": [[', "unexpected end of input", 2),
    ("empty file", "", "unexpected end of input", 1),
    ("garbage", b"\x00\xff\xfe\x80garbage\n\x01", "a NUL byte in the scene text", 1),
    ("NUL later", b"{\n  \"background\": 1\x00}", "a NUL byte in the scene text", 2),
    ("top-level array", "[1, 2]", "a scene must be a JSON object", None),
    ("trailing comma", '{"background": 1,}', "syntax error", 1),
    ("deep nesting", "[" * 100000, "nested deeper than the limit of 64", 1),
    ("10 MB string", '{"objects": [{"name": "' + "a" * (10 << 20) + '"}]}', "objects[0].name: string of 10485760 bytes is longer than the limit", 1),
    ("bad utf-8", b'{"objects": [{"name": "\xc3\x28"}]}', "UTF-8", 1),
    ("both kinds", obj('"polygons": [], "mesh": "a.obj"'), "objects[1]: has both 'polygons' and 'mesh'", 1),
    # Scene version 2's lighting keys.
    ("cutoff 120", '{"lights": [{},\n {"type": "spot", "direction": [0,0,-1], "cutoff_deg": 120}]}',
     "lights[1].cutoff_deg: must be in (0, 90], got 120", 2),
    ("spot without cutoff", '{"lights": [{"type": "spot", "direction": [0,0,-1]}]}', "lights[0]: a spot light needs \"cutoff_deg\"", 1),
    ("attenuation 0", '{"lights": [{"attenuation": [0, 0, 0]}]}', "lights[0].attenuation: must not be [0, 0, 0]", 1),
    ("specular model", '{"render": {"specular_model": "blin"}}', "render.specular_model: expected 'phong' or 'blinn', got \"blin\" (did you mean 'blinn'?)", 1),
]

# (name, --set argument, expected text) against a good scene; errors name <command line>.
SETS = [
    ("bare word", "objects[0].name=bunny", "<command line>: --set objects[0].name: value 'bunny' is not JSON"),
    ("negative", "objects[0].material.shininess=-3", "<command line>: --set objects[0].material.shininess: must be >= 0, got -3"),
    ("typo", "objects[0].material.shinyness=3", "did you mean objects[0].material.shininess?"),
    ("index past end", "lights[2].diffuse=[1,0,0]", "index 2 is out of range: 'lights' has 2 entries (valid: 0..1)"),
    ("no equals", "render.two_sided", "<command line>: --set: expected PATH=VALUE"),
    ("bad path", "objects[x]=1", "bad path at character 9"),
    ("eye at target", "camera.eye=[0,0,0]", "--set camera.eye: camera.eye equals camera.target"),
    ("light type", 'lights[0].type="sun"', "--set lights[0].type: expected 'point', 'directional' or 'spot', got \"sun\""),
    ("zero direction", "lights[0].direction=[0,0,0]", "--set lights[0].direction: must be a nonzero vector"),
    # Beyond a drawing bound (scene/render_limits.hpp), checked once the scene is whole: still the --set's fault.
    ("shininess 1e308", "objects[0].material.shininess=1e308", "<command line>: --set objects[0].material.shininess: must be <= 1e6, got 1e+308"),
    ("colour 1e7", "lights[0].diffuse=[1,1e7,1]", "<command line>: --set lights[0].diffuse[1]: must be <= 1e6"),
]

def run(args, prefix=()):
    return subprocess.run(list(prefix) + [exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)

failures = []
checked = [0]
def check(name, shown_file, args, expect, line, prefix=()):
    checked[0] += 1
    p = run(args, prefix)
    err = p.stderr.decode("utf-8", "replace")
    lines = err.splitlines()
    why = []
    if p.returncode != 2: why.append("exit status %d, expected 2" % p.returncode)
    if len(lines) != 1: why.append("%d lines on stderr, expected 1" % len(lines))
    first = lines[0] if lines else ""
    m = re.match(r"phongview: error: (.*?)(?::(\d+)(?::(\d+))?)?: (.*)$", first)
    if not m or m.group(1) != shown_file: why.append("not 'phongview: error: %s[:LINE[:COL]]: ...'" % shown_file)
    if expect not in first: why.append("message lacks %r" % expect)
    if line is not None and (not m or m.group(2) != str(line)): why.append("expected line %s" % line)
    if "Traceback" in err or "terminate called" in err or "AddressSanitizer" in err: why.append("crash output")
    if why: failures.append("%s: %s\n    got: %s" % (name, "; ".join(why), first[:300]))

os.mkdir(os.path.join(tmp, "adir.obj"))
out_png = os.path.join(tmp, "x.png")
for i, (name, content, expect, line) in enumerate(CASES):
    if content is None: content = obj('"mesh": "adir.obj"')
    path = os.path.join(tmp, "case%02d.json" % i)
    with open(path, "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode())
    check(name, path, ["render", path, "-o", out_png], expect, line)

good = os.path.join(tmp, "good.json")
with open(good, "w") as f: f.write(GOOD)
for name, arg, expect in SETS:
    check("--set " + name, "<command line>", ["render", good, "-o", out_png, "--set", arg], expect, None)

# File-level faults: missing, a directory, unreadable, too big.
check("missing file", os.path.join(tmp, "none.json"), ["render", os.path.join(tmp, "none.json"), "-o", out_png], "file not found", None)
os.mkdir(os.path.join(tmp, "dir.json"))
check("directory", os.path.join(tmp, "dir.json"), ["render", os.path.join(tmp, "dir.json"), "-o", out_png], "is a directory", None)
locked = os.path.join(tmp, "locked.json")
with open(locked, "w") as f: f.write(GOOD)
os.chmod(locked, 0)
# Root reads any file, so as root the binary runs as nobody for this case.
as_nobody = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] if os.geteuid() == 0 else []
if as_nobody:
    os.chmod(tmp, 0o777)
check("unreadable", locked, ["render", locked, "-o", os.path.join(tmp, "locked.png")], "cannot be read", None,
      prefix=as_nobody)
big = os.path.join(tmp, "big.json")
with open(big, "wb") as f: f.truncate((64 << 20) + 1)
check("too big", big, ["render", big, "-o", out_png], "exceeds the limit of 67108864 bytes", None)

total = checked[0]
if failures:
    print("%d of %d malformed inputs failed:" % (len(failures), total))
    for f in failures: print("  " + f)
    sys.exit(1)
print("all %d malformed inputs: exit 2, one line, right key or line" % total)
PYEOF
