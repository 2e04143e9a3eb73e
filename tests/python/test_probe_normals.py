"""phongview.probe and phongview.normals against the objects `phongview probe`
and `phongview normals --json` print, and the reference image."""
import json
import math

import numpy as np
import pytest

import phongview
from conftest import ROOT, cli, set_words


@pytest.fixture(autouse=True)
def _chdir(monkeypatch):
    monkeypatch.chdir(ROOT)


def _finite(value):
    """No NaN or infinity anywhere in a returned object."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return True


PROBES = [
    ("assets/scenes/chain.json", (160, 120), (80, 60), None),
    ("assets/scenes/chain.json", (160, 120), (0, 0), None),  # the background
    ("assets/scenes/shadows.json", (200, 150), (100, 100), None),
    ("assets/scenes/shadows.json", (200, 150), (40, 120), {"render.specular_model": "blinn"}),
    ("tests/data/scenes/mixed.json", (240, 180), (150, 90), None),
    ("tests/data/meshes/cube.obj", (128, 128), (64, 64), {"objects[0].material.shininess": 3}),
]


@pytest.mark.parametrize("scene,size,pixel,sets", PROBES)
def test_probe_is_the_cli_probe_object(scene, size, pixel, sets):
    got = phongview.probe(scene, pixel=pixel, size=size, set=sets)
    want = json.loads(cli("probe", scene, "--pixel", "%d,%d" % pixel, "--size", "%dx%d" % size,
                          *set_words(sets)).stdout)
    assert got == want
    assert _finite(got)


def test_probe_sees_the_pixel_render_draws():
    img = phongview.render("assets/scenes/chain.json", size=(160, 120))
    p = phongview.probe("assets/scenes/chain.json", pixel=(80, 60), size=(160, 120))
    assert p["rendered_rgb8"] == img[60, 80].tolist()


NORMALS = ["assets/scenes/chain.json", "tests/data/scenes/mixed.json", "tests/data/scenes/explain_hard.json",
           "tests/data/meshes/concave_l.obj", "tests/data/meshes/cube.ply", "tests/data/meshes/blender_created_by.ply"]


@pytest.mark.parametrize("scene", NORMALS)
def test_normals_is_the_cli_normals_object(scene):
    got = phongview.normals(scene)
    assert got == json.loads(cli("normals", scene, "--json").stdout)
    assert _finite(got)


@pytest.mark.parametrize("scene", NORMALS)
def test_normals_explain_is_the_cli_object(scene):
    got = phongview.normals(scene, explain=True)
    assert got == json.loads(cli("normals", scene, "--explain", "--json").stdout)
    assert _finite(got)
    last = got["faces"] - 1
    assert phongview.normals(scene, explain=True, face=last) == json.loads(
        cli("normals", scene, "--explain", "--face", last, "--json").stdout)


def test_normals_of_a_dict_are_those_of_the_same_file():
    scene = json.loads((ROOT / "tests/data/scenes/explain_hard.json").read_text())
    assert phongview.normals(scene) == phongview.normals("tests/data/scenes/explain_hard.json")


def test_reference_is_the_contract_the_probe_predicts():
    # The probe's expected_rgb8 is the CPU contract at the pixel centre, as the reference computes it.
    ref = phongview.reference("assets/scenes/shadows.json", size=(120, 90))
    assert ref.shape == (90, 120, 3) and ref.dtype == np.uint8 and isinstance(ref, phongview.Image)
    for x, y in [(60, 60), (10, 80), (100, 30), (0, 0)]:
        p = phongview.probe("assets/scenes/shadows.json", pixel=(x, y), size=(120, 90))
        assert ref[y, x].tolist() == p["expected_rgb8"], (x, y)


def test_reference_follows_set_and_the_scene_terms():
    full = phongview.reference("assets/scenes/chain.json", size=(80, 60))
    dim = phongview.reference("assets/scenes/chain.json", size=(80, 60),
                              set={"render.terms": {"diffuse": False, "specular": False}})
    lit = full.astype(int).sum(axis=2) > dim.astype(int).sum(axis=2)
    assert lit.any() and (full.astype(int) >= dim.astype(int)).all()
