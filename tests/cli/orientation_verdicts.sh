#!/bin/bash
# normals --json's closed/orientation verdicts, whole file and per object, on
# hand-made meshes; the text names the same verdict; render warns once when
# a closed object faces inward, and not when it faces out or is two-sided.
source "$(dirname "$0")/common.bash"

python3 - "$tmp" <<'PY'
import sys
d = sys.argv[1]
v = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
# The unit cube, each face listed counter-clockwise seen from outside (normals
# -z, +z, -y, +y, -x, +x by the right-hand rule), 1-based OBJ indices.
cube = [[1, 4, 3, 2], [5, 6, 7, 8], [1, 2, 6, 5], [4, 8, 7, 3], [1, 5, 8, 4], [2, 3, 7, 6]]
def write(name, faces, verts=v):
    with open("%s/%s.obj" % (d, name), "w") as f:
        for p in verts: f.write("v %g %g %g\n" % p)
        for q in faces: f.write("f %s\n" % " ".join(map(str, q)))
write("outward", cube)
write("inward", [q[::-1] for q in cube])                 # every face reversed
write("open", cube[:1] + cube[2:])                       # the top (+z) face left out
write("flipped", cube[:1] + [cube[1][::-1]] + cube[2:])  # the top face alone reversed
# Three triangles on the edge a-b, all three listing it a -> b.
write("fin", [[1, 2, 3], [1, 2, 4], [1, 2, 5]], [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)])
PY
cat >"$tmp/two.json" <<EOF2
{"objects": [{"name": "out", "mesh": "$tmp/outward.obj"}, {"name": "in", "mesh": "$tmp/inward.obj"}]}
EOF2
cat >"$tmp/apart.json" <<EOF2
{"objects": [{"name": "out", "mesh": "$tmp/outward.obj"},
             {"name": "in", "mesh": "$tmp/inward.obj", "transform": {"translate": [2, 0, 0]}}]}
EOF2

verdict() {  # verdict FILE CLOSED ORIENTATION BOUNDARY NON_MANIFOLD INCONSISTENT: the whole file's and its one object's
  "$PV" normals "$1" --json >"$tmp/n.json" && python3 - "$tmp/n.json" "$2" "$3" "$4" "$5" "$6" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
want = {"closed": sys.argv[2] == "true", "orientation": sys.argv[3],
        "boundary_edges": int(sys.argv[4]), "non_manifold_edges": int(sys.argv[5])}
got = {k: j[k] for k in want}
assert got == want and j["inconsistent_edges"] == int(sys.argv[6]), (got, j["inconsistent_edges"])
o = j["objects"][0]
assert len(j["objects"]) == 1 and {k: o[k] for k in want} == want, o
PY
}
# Hand counts: the cube has 12 edges, each shared by two faces in opposite
# directions; reversing every face keeps that and makes the volume negative;
# leaving out the top leaves its 4 edges on one face; reversing the top alone
# makes its 4 edges run the same way in both faces (still two faces each).
# The fin: edge a-b used by three faces (non-manifold, not inconsistent),
# the other two edges of each triangle on one face only.
check "cube outward" verdict "$tmp/outward.obj" true outward 0 0 0
check "cube inward" verdict "$tmp/inward.obj" true inward 0 0 0
check "open box" verdict "$tmp/open.obj" false open 4 0 0
check "one face flipped" verdict "$tmp/flipped.obj" true inconsistent 0 0 4
check "three faces on one edge" verdict "$tmp/fin.obj" false open 6 1 0

# Two cubes on the same corners: as one file every edge has four faces
# (non-manifold, open); each object on its own is closed, one out, one in.
two_objects() {
  "$PV" normals "$tmp/two.json" --json >"$tmp/n.json" && python3 - "$tmp/n.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert (j["closed"], j["orientation"], j["non_manifold_edges"], j["boundary_edges"]) == (False, "open", 12, 0), j
got = [(o["name"], o["closed"], o["orientation"], o["boundary_edges"], o["non_manifold_edges"]) for o in j["objects"]]
assert got == [("out", True, "outward", 0, 0), ("in", True, "inward", 0, 0)], got
PY
}
check "per object" two_objects
# Apart, the two are closed components: the file is closed, and inward as not every component faces out.
apart() {
  "$PV" normals "$tmp/apart.json" --json >"$tmp/n.json" && python3 - "$tmp/n.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert (j["closed"], j["orientation"], j["components"]) == (True, "inward", 2), j
assert [o["orientation"] for o in j["objects"]] == ["outward", "inward"], j["objects"]
PY
}
check "apart" apart

check "text names inward" bash -c '"$0" normals "$1" | grep -q "^  orientation inward: "' "$PV" "$tmp/inward.obj"
check "text names open" bash -c '"$0" normals "$1" | grep -q "^  orientation open: "' "$PV" "$tmp/open.obj"
check "text names inconsistent" bash -c '"$0" normals "$1" | grep -q "^  orientation inconsistent: "' "$PV" "$tmp/flipped.obj"

warn="faces inward: rendered one-sided as it is; render.two_sided=true or Re-orient shows the outside"
"$PV" render "$tmp/apart.json" -o "$tmp/a.png" --size 64x48 2>"$tmp/err"
check "render warns once" [ "$(grep -c 'warning' "$tmp/err")" -eq 1 ]
check "render names the inward object" grep -qxF "phongview: warning: in $warn" "$tmp/err"
"$PV" render "$tmp/outward.obj" -o "$tmp/b.png" --size 64x48 2>"$tmp/err"
check "outward: no warning" bash -c '! grep -q warning "$0"' "$tmp/err"
"$PV" render "$tmp/inward.obj" -o "$tmp/c.png" --size 64x48 --set render.two_sided=true 2>"$tmp/err"
check "two-sided: no warning" bash -c '! grep -q warning "$0"' "$tmp/err"
exit $fail
