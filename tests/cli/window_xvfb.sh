#!/usr/bin/env bash
# The window under Xvfb: --frames 5 --screenshot shows the scene and the ImGui
# panels; an idle window draws at most a few frames in 2 s; with no display the
# viewer says so in one line and writes phongview.png. $1: phongview, $2: repo root.
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v xvfb-run >/dev/null || fail "xvfb-run is not installed (Debian package xvfb)"

# 1. Five frames and a screenshot of the default scene, UI included.
xvfb-run -a -s "-screen 0 1280x800x24" "$bin" --frames 5 --screenshot out.png 2>err.txt \
  || fail "phongview --frames 5 --screenshot exited $? ($(cat err.txt))"
[ -s out.png ] || fail "no screenshot written"

# Decode the PNG (8-bit RGB, no interlace, as png_write writes) with zlib only.
python3 - out.png <<'PY' || fail "the screenshot does not show the scene and the panels"
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n'
pos, idat = 8, b''
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR': w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
    if kind == b'IDAT': idat += body
    pos += 12 + n
assert depth == 8 and ctype == 2, (depth, ctype)
raw, bpp, stride = zlib.decompress(idat), 3, w * 3
rows, prev = [], bytearray(stride)
for y in range(h):  # undo the per-row PNG filters
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        p = a + b - c
        pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)][f]
        line[i] = (line[i] + pred) & 255
    rows.append(line); prev = line
px = lambda x, y: tuple(rows[y][3 * x:3 * x + 3])
bg = (26, 26, 26)  # the default scene's background 0.1 -> round(25.5) = 26
panel = sum(px(x, y) != bg for x in range(20, 360, 4) for y in range(40, 600, 4))
scene = sum(px(x, y) != bg and px(x, y)[0] > px(x, y)[2] + 20 for x in range(500, 800, 4) for y in range(200, 600, 4))
print(f"screenshot {w}x{h}: panel pixels not background {panel}, warm scene pixels {scene}")
sys.exit(0 if w == 1280 and h == 720 and panel > 2000 and scene > 2000 else 1)
PY

# 2. Idle: no input for 2 s draws the start-up frames and nothing after them.
line=$(xvfb-run -a -s "-screen 0 1280x800x24" "$bin" --quit-after 2 --report-frames 2>&1 >/dev/null | grep 'drew') \
  || fail "no frame report"
frames=$(echo "$line" | sed -E 's/.*drew ([0-9]+) frames.*/\1/')
echo "idle window: $line"
[ "$frames" -le 4 ] || fail "an idle window drew $frames frames in 2 s (want at most 4: the start-up frames)"

# 3. No display: one line on stderr, phongview.png written, exit 0.
env -u DISPLAY -u WAYLAND_DISPLAY "$bin" 2>nodisp.txt || fail "no-display run exited $?"
[ "$(wc -l <nodisp.txt)" -eq 1 ] || fail "no-display run printed $(wc -l <nodisp.txt) lines: $(cat nodisp.txt)"
grep -q "no display" nodisp.txt || fail "the line does not say there is no display: $(cat nodisp.txt)"
grep -q "phongview.png" nodisp.txt || fail "the line does not say where the PNG is"
[ -s phongview.png ] || fail "phongview.png not written"
echo "ok: $(cat nodisp.txt)"
