"""Shared helpers of the Python module's tests: the phongview command beside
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


@pytest.fixture
def root():
    return ROOT
