"""phongview.render and phongview.stats against `phongview render`: the
same pixels as the PNG the command writes, the same --stats object."""
import numpy as np
import pytest

import phongview
from conftest import ROOT, cli, cli_image, set_words, torus, write_ply

SCENES = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "assets" / "scenes").glob("*.json")) + sorted(
    str(p.relative_to(ROOT)) for p in (ROOT / "tests" / "data" / "scenes").glob("*.json")) + [
    "tests/data/meshes/cube.obj", "tests/data/meshes/cube.ply", "tests/data/meshes/cube.off",
    "tests/data/meshes/cube_ascii.stl", "tests/data/meshes/concave_l.obj", "tests/data/meshes/blender_created_by.ply",
]

# The frame's variants reached through --set: false-colour views, shading
# frequencies, multisampling, overlays, two-sided lighting, terms switched off, Blinn.
CHAIN_SETS = [
    {"render.view": "cos_nl"},
    {"render.view": "specular_factor", "objects[0].material.shininess": 8},
    {"render.shading": "face"},
    {"render.shading": "vertex"},
    {"render.msaa": 4},
    {"render.normals": {"show": True}, "render.edges": {"show": True, "diagonals": True}},
    {"render.two_sided": True, "camera.eye": [0, 0, -6]},
    {"render.terms": {"ambient": False, "specular": False}},
    {"render.specular_model": "blinn"},
]


@pytest.fixture(autouse=True)
def _chdir(monkeypatch):
    monkeypatch.chdir(ROOT)  # the scenes' relative paths


@pytest.mark.parametrize("scene", SCENES)
@pytest.mark.parametrize("size", [(160, 120), (333, 201)])
def test_scene_file_renders_the_cli_pixels(tmp_path, scene, size):
    img = phongview.render(scene, size=size)
    assert isinstance(img, np.ndarray) and isinstance(img, phongview.Image)
    assert img.shape == (size[1], size[0], 3) and img.dtype == np.uint8
    np.testing.assert_array_equal(img, cli_image(tmp_path, scene, size))


def test_default_scene(tmp_path):
    np.testing.assert_array_equal(phongview.render(None, size=(200, 150)), cli_image(tmp_path, None, (200, 150)))


@pytest.mark.parametrize("sets", CHAIN_SETS, ids=lambda s: ",".join(s))
def test_set_means_what_the_cli_set_means(tmp_path, sets):
    scene = "assets/scenes/chain.json"
    img = phongview.render(scene, size=(240, 180), set=sets)
    np.testing.assert_array_equal(img, cli_image(tmp_path, scene, (240, 180), sets))
    # The override did something (two_sided: against the same view lit one-sided).
    base = {k: v for k, v in sets.items() if k == "camera.eye"}
    assert not np.array_equal(img, phongview.render(scene, size=(240, 180), set=base))


def test_a_dict_renders_as_the_same_scene_file(tmp_path):
    import json
    scene = json.loads((ROOT / "assets" / "scenes" / "shadows.json").read_text())
    np.testing.assert_array_equal(phongview.render(scene, size=(200, 160)),
                                  cli_image(tmp_path, "assets/scenes/shadows.json", (200, 160)))


def test_an_image_drawn_in_bands_is_the_cli_image(tmp_path):
    # Above 4 MPixel both draw in bands (render/offscreen_render.hpp, kBandedImagePixels).
    size = (2100, 2050)
    np.testing.assert_array_equal(phongview.render("assets/scenes/chain.json", size=size),
                                  cli_image(tmp_path, "assets/scenes/chain.json", size))


@pytest.mark.parametrize("triangles", [300_000, 2_100_000])
def test_large_numpy_meshes_render_as_the_same_file(tmp_path, triangles):
    # Above 200k faces the single frame's quick culling proof, above 2M its larger draw chunk
    # (src/cli/api.cpp); a small scene after them is drawn as a fresh process draws it.
    v, f = torus(triangles)
    write_ply(tmp_path / "torus.ply", v, f)
    img = phongview.render(phongview.mesh(v, f), size=(320, 240))
    np.testing.assert_array_equal(img, cli_image(tmp_path, tmp_path / "torus.ply", (320, 240)))
    np.testing.assert_array_equal(phongview.render("assets/scenes/chain.json", size=(120, 90)),
                                  cli_image(tmp_path, "assets/scenes/chain.json", (120, 90)))


def test_sizes_alternate_on_one_context(tmp_path):
    scene = "assets/scenes/shadows.json"
    a = phongview.render(scene, size=(64, 48))
    b = phongview.render(scene, size=(96, 200))
    c = phongview.render(scene, size=(64, 48))
    np.testing.assert_array_equal(a, c)
    np.testing.assert_array_equal(b, cli_image(tmp_path, scene, (96, 200)))


def _without_timings(stats):
    """All but what depends on the process: the times, and the programs compiled over the
    context's life (one context serves every call of the module)."""
    stats = dict(stats)
    stats.pop("timings_ms")
    stats.pop("programs_compiled")
    return stats


@pytest.mark.parametrize("scene", ["assets/scenes/chain.json", "assets/scenes/shadows.json",
                                   "tests/data/scenes/mixed.json", "tests/data/meshes/cube.obj"])
def test_stats_is_the_cli_stats_object(scene):
    import json
    got = phongview.stats(scene, size=(320, 240), set={"render.msaa": 2})
    want = json.loads(cli("render", scene, "-o", "/dev/null", "--size", "320x240", "--stats",
                          *set_words({"render.msaa": 2})).stdout)
    assert _without_timings(got) == _without_timings(want)
    assert set(got["timings_ms"]) == set(want["timings_ms"])
    assert got["timings_ms"]["encode"] == 0
    assert all(v >= 0 for v in got["timings_ms"].values())
