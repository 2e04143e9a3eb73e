"""What the Python module's tests share: the phongview command beside
the module (PHONGVIEW_EXE, set by CTest; else build/phongview), run as the
CLI tests run it, and its PNGs decoded with pngread (not phongview's code)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pngread  # noqa: E402

ROOT = HERE.parent.parent
EXE = os.environ.get("PHONGVIEW_EXE", str(ROOT / "build" / "phongview"))
PREFIX = "phongview: error: "


def cli(*args, check=True):
    """Runs phongview with args; returns the CompletedProcess (text)."""
    p = subprocess.run([EXE, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=300)
    if check and p.returncode != 0:
        raise AssertionError("phongview %s: exit %d: %s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p


def set_words(sets):
    words = []
    for path, value in (sets or {}).items():
        words += ["--set", "%s=%s" % (path, json.dumps(value))]
    return words


def cli_image(tmp_path, scene, size, sets=None):
    """The pixels of the PNG `phongview render` writes."""
    out = tmp_path / "cli.png"
    args = ["render"] + ([scene] if scene is not None else []) + ["-o", out, "--size", "%dx%d" % size]
    cli(*args, *set_words(sets))
    return pngread.read(out)


def cli_error(*args):
    """The error line of a refused command, without its prefix."""
    p = cli(*args, check=False)
    assert p.returncode == 2, (args, p.returncode, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(PREFIX), p.stderr
    return lines[0][len(PREFIX):]


def torus(triangles):
    """A closed torus of about `triangles` triangles as numpy arrays: vertices (N, 3), faces (F, 3)."""
    import numpy as np
    rings = max(3, int(round((triangles / 4) ** 0.5)))
    cols = max(3, triangles // (2 * rings))
    u = np.linspace(0, 2 * np.pi, rings, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, cols, endpoint=False)[None, :]
    r = 1 + 0.35 * np.cos(v)
    vertices = np.stack([r * np.cos(u), r * np.sin(u), 0.35 * np.sin(v) * np.ones_like(u)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(rings), np.arange(cols), indexing="ij")
    a, b = i * cols + j, ((i + 1) % rings) * cols + j
    c, d = ((i + 1) % rings) * cols + (j + 1) % cols, i * cols + (j + 1) % cols
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return vertices, faces


def write_ply(path, vertices, faces):
    """Binary PLY, coordinates as doubles: the same numbers as the arrays."""
    import numpy as np
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
              "property double z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (len(vertices), len(faces)))
    rec = np.zeros(len(faces), np.dtype([("n", "u1"), ("i", "<i4", (3,))]))
    rec["n"], rec["i"] = 3, faces
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(vertices, "<f8").tobytes())
        f.write(rec.tobytes())


@pytest.fixture
def root():
    return ROOT
