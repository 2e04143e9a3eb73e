#!/bin/bash
# phongview normals --explain: the lecture's steps for the chain and the hard
# cases, checked against hand-derived vectors; --face and its errors.
set -u
bin=$1; root=$2; fail=0
check() { if ! eval "$1"; then echo "FAIL: $1"; fail=1; fi; }
py() { python3 -c "$1" "$out" || { echo "FAIL: $2"; fail=1; }; }

# The chain: every face has BA = (-2,0,0), BC = (0,1,-dz) for dz = 0.8, 0, -0.8,
# so BA x BC = (0, -2dz, -2) (|.| = sqrt(4dz^2 + 4)) points away from the viewer
# and BC x BA agrees with the counter-clockwise winding.
out=$("$bin" normals "$root/assets/scenes/chain.json" --explain --json)
check '[ $? -eq 0 ]'
py '
import json, math, sys
j = json.loads(sys.argv[1]); e = j["explain"]
assert j["faces"] == 3 and len(e) == 3
close = lambda u, v: all(abs(a - b) <= 1e-12 for a, b in zip(u, v))
for f, dz in enumerate([0.8, 0.0, -0.8]):
    x = e[f]; L = math.sqrt(4 * dz * dz + 4)
    assert x["triangle"] == [4 * f, 4 * f + 1, 4 * f + 2], x["triangle"]
    assert close(x["ba"], [-2, 0, 0]) and close(x["bc"], [0, 1, -dz]), (x["ba"], x["bc"])
    assert close(x["ba_x_bc"], [0, -2 * dz, -2]), x["ba_x_bc"]
    assert close([p - q for p, q in x["determinant"]], x["ba_x_bc"])
    assert abs(x["length"] - L) <= 1e-12, x["length"]
    assert close(x["unit"], [0, -2 * dz / L, -2 / L]), x["unit"]
    assert close(x["newell"], [0, 2 * dz / L, 2 / L]), x["newell"]
    assert abs(x["angle_rad"]) <= 1e-12
    assert x["agrees_with_winding"] is False and x["agreeing_order"] == "bc_x_ba"
    assert x["verdict"] == "ok", x
' chain

# Hard cases, one object each (tests/data/scenes/explain_hard.json).
out=$("$bin" normals "$root/tests/data/scenes/explain_hard.json" --explain --json)
check '[ $? -eq 0 ]'
py '
import json, math, sys
e = json.loads(sys.argv[1])["explain"]
close = lambda u, v: all(abs(a - b) <= 1e-12 for a, b in zip(u, v))
assert [x["verdict"] for x in e] == ["collinear", "reflex", "non_planar", "degenerate"], [x["verdict"] for x in e]
c, r, n, d = e
assert close(c["ba"], [-1, 0, 0]) and close(c["bc"], [1, 0, 0]) and c["length"] == 0 and c["unit"] is None
assert close(c["newell"], [0, 0, 1])
assert close(r["ba"], [1, 1, 0]) and close(r["bc"], [-1, 1, 0]) and close(r["ba_x_bc"], [0, 0, 2])
assert close(r["newell"], [0, 0, 1]) and abs(r["angle_rad"] - math.pi) <= 1e-12 and r["agrees_with_winding"] is True
s = math.sqrt(4.5)   # Newell: (1,0,0)x(1,1,0) + (1,1,0)x(0,1,0.5) = (0.5,-0.5,2)
assert close(n["ba_x_bc"], [0, 0, -1]) and close(n["newell"], [0.5 / s, -0.5 / s, 2 / s]), n["newell"]
assert abs(n["angle_rad"] - math.atan2(math.sqrt(0.5), 2)) <= 1e-12
assert d["newell"] is None and d["unit"] is None and d["angle_rad"] is None
assert all(x["reason"].endswith(".") for x in e)
' hard

# --face K gives that face alone; the text form names the verdict.
out=$("$bin" normals "$root/tests/data/scenes/explain_hard.json" --explain --face 2 --json)
py 'import json, sys; e = json.loads(sys.argv[1])["explain"]; assert len(e) == 1 and e[0]["face"] == 2 and e[0]["object"] == "non_planar"' face
txt=$("$bin" normals "$root/assets/scenes/chain.json" --explain --face 0)
check '[[ "$txt" == *"n_z = a_x b_y - b_x a_y = -2 - 0 = -2"* && "$txt" == *"BC x BA agrees with the winding"* ]]'

# Bad --face: exit 2, one line naming --face.
for bad in "--face 3" "--face -1" "--face x" "--face 1"; do
  extra=--explain; [ "$bad" = "--face 1" ] && extra=
  err=$("$bin" normals "$root/assets/scenes/chain.json" $extra $bad 2>&1 >/dev/null); rc=$?
  check "[ $rc -eq 2 ]"
  check "[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]"
  check "[[ \"$err\" == 'phongview: error: '*'--face'* ]]"
done
exit $fail
