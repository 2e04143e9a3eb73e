"""A small PNG reader for the Python module's tests, independent of phongview's
own PNG code: 8-bit RGB or RGBA, not interlaced, any of the five row filters.
read(path) -> numpy array (H, W, channels) uint8, row 0 at the top."""
import struct
import zlib

import numpy as np


def _unfilter_row(kind, line, prev, bpp):
    if kind == 0:
        return line
    if kind == 1:  # Sub: each byte plus the one bpp before it, a running sum per channel
        return np.cumsum(line.reshape(-1, bpp), axis=0, dtype=np.uint8).reshape(-1)
    if kind == 2:  # Up
        return (line + prev).astype(np.uint8)
    out = line.astype(np.int32)
    p = prev.astype(np.int32)
    for i in range(len(out)):
        a = out[i - bpp] if i >= bpp else 0
        b = p[i]
        if kind == 3:  # Average
            out[i] = (out[i] + (a + b) // 2) & 255
        else:  # Paeth
            c = p[i - bpp] if i >= bpp else 0
            est = a + b - c
            pa, pb, pc = abs(est - a), abs(est - b), abs(est - c)
            out[i] = (out[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    return out.astype(np.uint8)


def read_bytes(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w, h, channels = 8, [], 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc, = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert zlib.crc32(kind + body) == crc, "bad CRC in %r" % kind
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "only 8-bit RGB or RGBA"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + n
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8).reshape(h, w * channels + 1)
    kinds = raw[:, 0]
    if (kinds == 1).all():  # every row Sub (what phongview writes): all rows at once
        return np.cumsum(raw[:, 1:].reshape(h, w, channels), axis=1, dtype=np.uint8)
    rows = np.zeros((h, w * channels), np.uint8)
    prev = np.zeros(w * channels, np.uint8)
    for y in range(h):
        prev = rows[y] = _unfilter_row(int(kinds[y]), raw[y, 1:], prev, channels)
    return rows.reshape(h, w, channels)


def read(path):
    with open(path, "rb") as f:
        return read_bytes(f.read())
