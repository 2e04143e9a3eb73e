#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB in build/) and checks it without
# installing it on this machine: its contents and control fields, that apt
# resolves its dependencies (a simulated install), and, unpacked into a
# scratch root, that its phongview runs (--version, render, the man page)
# and its Python package imports and renders with /usr/bin/python3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PHONGVIEW_BUILD_DIR:-$root/build}
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls -t "$build"/phongview_*.deb | head -1)
echo "== $deb"
dpkg-deb -I "$deb" | sed -n '/Package:/,$p'
dpkg-deb -c "$deb" | awk '{print $6}'
for want in ./usr/bin/phongview ./usr/share/man/man1/phongview.1.gz ./usr/lib/python3/dist-packages/phongview/__init__.py; do
  dpkg-deb -c "$deb" | awk '{print $6}' | grep -qx "$want" || { echo "check-deb: $want missing" >&2; exit 1; }
done
dpkg-deb -c "$deb" | awk '{print $6}' | grep -q '^./usr/lib/python3/dist-packages/phongview/_phongview\..*\.so$' ||
  { echo "check-deb: the compiled module is missing" >&2; exit 1; }
if command -v apt-get >/dev/null; then
  echo "== apt-get install --simulate"
  apt-get install --simulate --no-install-recommends "$deb" 2>&1 | grep -E '^(Inst|Conf|E:)|phongview' || true
  apt-get install --simulate --no-install-recommends "$deb" >/dev/null 2>&1 ||
    { echo "check-deb: apt cannot resolve the dependencies" >&2; exit 1; }
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg -x "$deb" "$scratch"
cd "$scratch"
export PATH="$scratch/usr/bin:$PATH" PYTHONPATH="$scratch/usr/lib/python3/dist-packages"
echo "== from $scratch"
phongview --version
phongview render "$scratch/usr/share/phongview/scenes/chain.json" -o "$scratch/chain.png" --size 320x240
man -l "$scratch/usr/share/man/man1/phongview.1.gz" | head -4
/usr/bin/python3 -c '
import numpy as np, phongview, sys
assert phongview.__file__.startswith(sys.argv[1]), phongview.__file__
v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
m = phongview.mesh(v, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
img = phongview.render(m, size=(64, 48))
print("import phongview:", phongview.__file__, img.shape, phongview.probe(m, pixel=(32, 24), size=(64, 48))["backend"])
' "$scratch"
echo "check-deb: $deb is complete, its dependencies resolve, and it runs from a scratch root"
