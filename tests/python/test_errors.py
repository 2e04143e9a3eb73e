"""Bad input of each kind the command line refuses raises phongview.InputError
with the command's message (its error line without "phongview: error: ") and
the file, line and column of it; no GL context raises ContextError."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

import phongview
from conftest import EXE, ROOT, cli_error

TRI = "[[0,0,0],[1,0,0],[0,1,0]]"
GOOD = '{"objects": [{"polygons": [%s]}], "lights": [{}, {}]}' % TRI

# (name, file name, content): scene and mesh files the command refuses.
FILES = [
    ("shininess", "s.json", '{"objects": [{"polygons": [%s], "material": {"shininess": -3}}]}' % TRI),
    ("typo", "s.json", '{\n"lihgts": []}'),
    ("syntax", "s.json", '{"background":\n  [1, 1,, 1]}'),
    ("NaN", "s.json", '{"background": NaN}'),
    ("truncated", "s.json", '{"objects": [\n  {"polygons": [['),
    ("NUL", "s.json", '{\n  "background": 1\x00}'),
    ("version", "s.json", '{"version": 3}'),
    ("camera", "s.json", '{"camera": {"eye": [1,1,1], "target": [1,1,1]}}'),
    ("mesh missing", "s.json", '{"objects": [{"mesh": "nope/missing.obj"}]}'),
    ("far coordinates", "s.json", '{"objects": [{"polygons": [[[0,0,0],[1e16,0,0],[0,1,0]]]}]}'),
    ("spot", "s.json", '{"lights": [{},\n {"type": "spot", "direction": [0,0,-1], "cutoff_deg": 120}]}'),
    ("obj index", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
    ("obj points only", "m.obj", "v 0 0 0\nv 1 0 0\np 1\n"),
    ("obj face of two", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2\n"),
    ("obj number", "m.obj", "v 0 zero 0\n"),
    ("off counts", "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"),
    ("ply header", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0 0\n"),
    ("stl", "m.stl", "solid x\n  facet normal 0 0 1\n   outer loop\n    vertex 0 0\n"),
    ("extension", "s.txt", GOOD),
]


def _where(message):
    """FILE, LINE, COLUMN as the message's head names them."""
    m = re.match(r"(.*?)(?::(\d+)(?::(\d+))?)?: ", message)
    return m.group(1), m.group(2) and int(m.group(2)), m.group(3) and int(m.group(3))


@pytest.mark.parametrize("name,file_name,content", FILES, ids=[f[0] for f in FILES])
@pytest.mark.parametrize("call", ["render", "probe", "normals"])
def test_a_refused_file_raises_the_cli_message(tmp_path, name, file_name, content, call):
    path = tmp_path / file_name
    path.write_bytes(content.encode())
    if call == "render":
        want = cli_error("render", path, "-o", tmp_path / "x.png", "--size", "64x48")
        do = lambda: phongview.render(str(path), size=(64, 48))  # noqa: E731
    elif call == "probe":
        want = cli_error("probe", path, "--pixel", "3,4", "--size", "64x48")
        do = lambda: phongview.probe(path, pixel=(3, 4), size=(64, 48))  # noqa: E731
    else:
        p = subprocess.run([EXE, "normals", str(path), "--json"], capture_output=True, text=True)
        if p.returncode == 0:  # normals reads what drawing refuses (coordinates beyond 1e15): so does the module
            assert phongview.normals(path) == json.loads(p.stdout)
            return
        want = cli_error("normals", path, "--json")
        do = lambda: phongview.normals(path)  # noqa: E731
    with pytest.raises(phongview.InputError) as e:
        do()
    assert str(e.value) == want
    file, line, column = _where(want)
    assert (e.value.file, e.value.line, e.value.column) == (file, line, column)


def test_a_missing_file_and_a_directory(tmp_path):
    for path in [tmp_path / "none.json", tmp_path / "none.obj"]:
        with pytest.raises(phongview.InputError) as e:
            phongview.render(path)
        assert str(e.value) == cli_error("render", path, "-o", tmp_path / "x.png")
        assert e.value.file == str(path)
    (tmp_path / "d.json").mkdir()
    with pytest.raises(phongview.InputError, match="is a directory"):
        phongview.render(tmp_path / "d.json")


# (name, set, size, pixel): arguments the command refuses, given as the call's.
ARGS = [
    ("set negative", {"objects[0].material.shininess": -3}, (64, 48), None),
    ("set typo", {"objects[0].material.shinyness": 3}, (64, 48), None),
    ("set past the end", {"lights[2].diffuse": [1, 0, 0]}, (64, 48), None),
    ("set bad path", {"objects[x]": 1}, (64, 48), None),
    ("set light type", {"lights[0].type": "sun"}, (64, 48), None),
    ("size 0", None, (0, 48), None),
    ("size too large", None, (16385, 2), None),
    ("size negative", None, (-5, 3), None),
    ("pixel outside", None, (64, 48), (64, 0)),
    ("pixel negative", None, (64, 48), (3, -1)),
]


@pytest.mark.parametrize("name,sets,size,pixel", ARGS, ids=[a[0] for a in ARGS])
def test_refused_arguments_raise_the_cli_message(tmp_path, name, sets, size, pixel):
    good = tmp_path / "good.json"
    good.write_text(GOOD)
    words = ["--size", "%dx%d" % size]
    for k, v in (sets or {}).items():
        words += ["--set", "%s=%s" % (k, json.dumps(v))]
    with pytest.raises(phongview.InputError) as e:
        if pixel is None:
            phongview.render(good, size=size, set=sets)
        else:
            phongview.probe(good, pixel=pixel, size=size, set=sets)
    if pixel is None:
        want = cli_error("render", good, "-o", tmp_path / "x.png", *words)
    else:
        want = cli_error("probe", good, "--pixel", "%d,%d" % pixel, *words)
    assert str(e.value) == want
    assert e.value.file is None and e.value.line is None  # the command line, not a file


def test_backend_and_face_refused_as_the_cli_refuses_them(tmp_path):
    with pytest.raises(phongview.InputError) as e:
        phongview.render(None, size=(8, 8), backend="vulkan")
    assert str(e.value) == cli_error("render", "-o", tmp_path / "x.png", "--size", "8x8", "--backend", "vulkan")
    # Of several faults, the one the command reports first.
    with pytest.raises(phongview.InputError) as e:
        phongview.probe(None, pixel=(99, 0), size=(8, 8), backend="vulkan", set={"x": 1})
    assert str(e.value) == cli_error("probe", "--pixel", "99,0", "--size", "8x8", "--backend", "vulkan",
                                     "--set", "x=1")
    with pytest.raises(phongview.InputError) as e:
        phongview.render(None, size=(0, 8), backend="vulkan")
    assert str(e.value) == cli_error("render", "-o", tmp_path / "x.png", "--size", "0x8", "--backend", "vulkan")
    chain = str(ROOT / "assets/scenes/chain.json")
    for face in [3, -1]:
        with pytest.raises(phongview.InputError) as e:
            phongview.normals(chain, explain=True, face=face)
        assert str(e.value) == cli_error("normals", chain, "--explain", "--face", str(face), "--json")
    with pytest.raises(phongview.InputError) as e:
        phongview.normals(chain, face=0)
    assert str(e.value) == cli_error("normals", chain, "--face", "0", "--json")


def test_a_dict_error_names_its_line_in_the_written_text():
    scene = {"objects": [{"polygons": [[[0, 0, 0], [1, 0, 0], [0, 1, 0]]], "material": {"shininess": -3}}]}
    with pytest.raises(phongview.InputError) as e:
        phongview.render(scene)
    assert "objects[0].material.shininess: must be >= 0, got -3" in str(e.value)
    assert e.value.file == "<dict>" and e.value.key == "objects[0].material.shininess"
    with pytest.raises(phongview.InputError, match="background: expected a colour"):
        phongview.render({"background": "grey"})
    with pytest.raises(phongview.InputError, match="syntax error"):  # JSON has no NaN: as in a file
        phongview.render({"background": float("nan")})


def test_wrong_python_types_are_type_errors():
    for bad in [dict(size=(1.5, 2)), dict(size=640), dict(backend=3), dict(set={1: 2})]:
        with pytest.raises(TypeError):
            phongview.render(None, **bad)
    with pytest.raises(TypeError):
        phongview.render(3.5)
    with pytest.raises(TypeError):
        phongview.probe(None, pixel=(1,))


def test_no_context_raises_context_error(tmp_path):
    # A process where neither backend can start: no EGL vendor library, and a
    # libOSMesa.so.8 without OSMesa's entry points. The command exits 3; the
    # module raises ContextError with the same message.
    libdir = tmp_path / "lib"
    libdir.mkdir()
    zlib_so = next(p for p in ["/lib/x86_64-linux-gnu/libz.so.1", "/usr/lib/x86_64-linux-gnu/libz.so.1",
                               "/lib/aarch64-linux-gnu/libz.so.1"] if os.path.exists(p))
    shutil.copy(zlib_so, libdir / "libOSMesa.so.8")
    env = dict(os.environ, LD_LIBRARY_PATH=str(libdir), __EGL_VENDOR_LIBRARY_DIRS=str(tmp_path / "none"),
               __EGL_VENDOR_LIBRARY_FILENAMES="", PHONGVIEW_NO_HUGEPAGES="1")
    p = subprocess.run([EXE, "render", "-o", str(tmp_path / "x.png"), "--size", "8x8"], env=env,
                       capture_output=True, text=True)
    assert p.returncode == 3, p.stderr
    want = p.stderr.strip()[len("phongview: error: "):]
    code = ("import phongview\n"
            "try:\n    phongview.render(None, size=(8, 8))\n"
            "except phongview.ContextError as e:\n    assert isinstance(e, RuntimeError); print(e)\n"
            "print(phongview.normals(None)['faces'])\n")  # what needs no context still works
    q = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert q.returncode == 0, q.stderr
    assert q.stdout.splitlines() == [want, "3"]
