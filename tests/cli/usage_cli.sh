#!/usr/bin/env bash
# --version and every subcommand's --help print to stdout and exit 0; the usage
# names the options each command takes; an output image other than .png and an
# unwritable output are refused with exit 2 and the reason.
# Args: $1 = phongview binary, $2 = repository root.
set -uo pipefail
source "$(dirname "$0")/common.bash"

"$PV" --version >"$tmp/out" 2>"$tmp/err"
check "--version exits 0" [ $? -eq 0 ]
check "--version prints 'phongview N.N' on stdout" grep -Eq '^phongview [0-9]+\.[0-9]+' "$tmp/out"
check "--version writes nothing on stderr" [ ! -s "$tmp/err" ]

for cmd in render probe normals bench sweep; do
  for h in --help -h; do
    "$PV" $cmd $h >"$tmp/out" 2>"$tmp/err"
    check "$cmd $h exits 0" [ $? -eq 0 ]
    check "$cmd $h prints its usage on stdout" grep -q "^  phongview $cmd " "$tmp/out"
    check "$cmd $h writes nothing on stderr" [ ! -s "$tmp/err" ]
  done
done
# --help wins over other words, even a bad one, and renders nothing.
"$PV" render --bogus -o "$tmp/x.png" --help >"$tmp/out" 2>"$tmp/err"
check "render --bogus --help exits 0 and prints the usage" [ $? -eq 0 ]
check "render --help writes no image" [ ! -e "$tmp/x.png" ]
"$PV" "$ROOT/assets/scenes/chain.json" --help >"$tmp/viewer" 2>"$tmp/err"
check "the viewer's --help exits 0" [ $? -eq 0 ]
check "the viewer's usage lists --probe X,Y" grep -q -- '--probe X,Y' "$tmp/viewer"

"$PV" --help >"$tmp/all" 2>&1
check "--help exits 0" [ $? -eq 0 ]
check "the usage shows render's FILE as optional" grep -q 'phongview render \[FILE\] -o OUT.png' "$tmp/all"
check "the usage shows probe's FILE as optional" grep -q 'phongview probe  \[FILE\] --pixel X,Y' "$tmp/all"
check "the usage shows normals' FILE as required" grep -q 'phongview normals FILE ' "$tmp/all"
check "the usage lists the viewer's --probe" grep -q -- '--probe X,Y' "$tmp/all"
check "the usage lists bench --smoke" grep -q 'phongview bench .*--smoke' "$tmp/all"
"$PV" probe --help >"$tmp/probe"
check "probe's usage lists --backend" grep -q -- '--backend' "$tmp/probe"
"$PV" bench --help >"$tmp/bench"
check "bench's usage lists --backend" grep -q -- '--backend' "$tmp/bench"
check "bench's usage lists --smoke" grep -q -- '--smoke' "$tmp/bench"

# An output image must be a PNG: refused before anything is rendered or written.
for ext in jpg JPEG tiff png.bak; do
  "$PV" render -o "$tmp/out.$ext" --size 8x8 >"$tmp/out" 2>"$tmp/err"
  check "render -o out.$ext exits 2" [ $? -eq 2 ]
  check "render -o out.$ext: one error line" one_error_line "$tmp/err"
  check "render -o out.$ext: names -o and the reason" grep -q -- '-o: .*must end in \.png' "$tmp/err"
  check "render -o out.$ext: writes nothing" [ ! -e "$tmp/out.$ext" ]
done
"$PV" render --out "$tmp/o.jpg" --size 8x8 2>"$tmp/err"
check "render --out o.jpg names --out" grep -q -- '--out: ' "$tmp/err"
"$PV" sweep --vary objects[0].material.shininess=1:10:2 -o "$tmp/s.gif" --size 8x8 >/dev/null 2>"$tmp/err"
check "sweep -o s.gif exits 2 naming -o" bash -c "[ $? -eq 2 ] && grep -q -- '-o: .*\.png' '$tmp/err'"
"$PV" render -o "$tmp/UPPER.PNG" --size 8x8 2>/dev/null
check "render -o UPPER.PNG is accepted" [ -s "$tmp/UPPER.PNG" ]

# A write that fails says why (the system's reason), naming the path.
"$PV" render -o "$tmp/no/such/dir/x.png" --size 8x8 2>"$tmp/err"
check "render into a missing folder exits 2" [ $? -eq 2 ]
check "... one error line" one_error_line "$tmp/err"
check "... naming the path and the reason" grep -q "no/such/dir/x.png: cannot write: No such file or directory" "$tmp/err"
mkdir "$tmp/ro" && chmod 500 "$tmp/ro"
if [ "$(id -u)" != 0 ]; then  # root writes anywhere
  "$PV" render -o "$tmp/ro/x.png" --size 8x8 2>"$tmp/err2"
  check "render into a read-only folder says Permission denied" grep -q "ro/x.png: cannot write: Permission denied" "$tmp/err2"
fi
chmod 700 "$tmp/ro"
exit $fail
