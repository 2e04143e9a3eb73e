"""The module's own behaviour: images (Image, _repr_png_, save_png), one
context for the process, threads, and the memory of many calls."""
import threading

import numpy as np
import pytest

import phongview
import pngread
from conftest import ROOT

CHAIN = str(ROOT / "assets/scenes/chain.json")
SHADOWS = str(ROOT / "assets/scenes/shadows.json")


def test_repr_png_shows_the_image():
    img = phongview.render(CHAIN, size=(120, 90))
    np.testing.assert_array_equal(pngread.read_bytes(img._repr_png_()), img)
    assert img[:, :, 0]._repr_png_() is None  # no longer an image: numpy's own repr


def test_save_png_writes_the_image(tmp_path):
    img = phongview.render(SHADOWS, size=(150, 100))
    phongview.save_png(img, tmp_path / "a.png")
    np.testing.assert_array_equal(pngread.read(tmp_path / "a.png"), img)
    rgba = np.dstack([img, np.full(img.shape[:2], 77, np.uint8)])
    img.save(str(tmp_path / "b.png"))
    phongview.save_png(rgba[::-1], tmp_path / "c.png")  # not contiguous: any array of the shape
    np.testing.assert_array_equal(pngread.read(tmp_path / "c.png"), rgba[::-1])


def test_save_png_is_atomic_and_refuses_what_it_cannot_write(tmp_path):
    target = tmp_path / "keep.png"
    target.write_bytes(b"old")
    with pytest.raises(phongview.InputError, match="expected an \\(H, W, 3\\) or \\(H, W, 4\\) array of uint8"):
        phongview.save_png(np.zeros((4, 4, 3), np.float32), target)
    with pytest.raises(phongview.InputError, match="got shape \\(4, 4\\)"):
        phongview.save_png(np.zeros((4, 4), np.uint8), target)
    with pytest.raises(phongview.InputError, match="writes PNG images only"):
        phongview.save_png(np.zeros((4, 4, 3), np.uint8), tmp_path / "x.jpg")
    with pytest.raises(phongview.InputError, match="cannot write"):
        phongview.save_png(np.zeros((4, 4, 3), np.uint8), tmp_path / "no" / "dir.png")
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.png"]  # no temporary file left


def test_two_threads_rendering_at_once_both_get_their_image():
    want = {CHAIN: phongview.render(CHAIN, size=(200, 150)), SHADOWS: phongview.render(SHADOWS, size=(160, 160))}
    got, errors = {}, []

    def work(scene, size, k):
        try:
            for i in range(8):
                got[(scene, k, i)] = phongview.render(scene, size=size)
        except Exception as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(CHAIN, (200, 150), 0)),
               threading.Thread(target=work, args=(SHADOWS, (160, 160), 1)),
               threading.Thread(target=lambda: [phongview.normals(CHAIN) for _ in range(20)])]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(got) == 16
    for (scene, _, _), img in got.items():
        np.testing.assert_array_equal(img, want[scene])


def test_the_gil_is_released_while_drawing():
    # A Python thread counts while the main thread renders a frame large enough to take a while.
    v = np.random.default_rng(1).normal(size=(60000, 3))
    m = phongview.mesh(v, np.arange(60000).reshape(-1, 3))
    phongview.render(m, size=(64, 64))
    stop, count = threading.Event(), [0]

    def spin():
        while not stop.is_set():
            count[0] += 1

    t = threading.Thread(target=spin)
    t.start()
    for _ in range(3):
        phongview.render(m, size=(1600, 1200))
    stop.set()
    t.join()
    assert count[0] > 1000


def _rss_kib():
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_500_renders_grow_resident_memory_by_less_than_20_mib():
    v = np.random.default_rng(2).normal(size=(3000, 3))
    m = phongview.mesh(v, np.arange(3000).reshape(-1, 3))
    scenes = [m, CHAIN, SHADOWS]
    for i in range(30):  # the driver's caches and the programs of each scene
        phongview.render(scenes[i % 3], size=(160, 120))
    before = _rss_kib()
    for i in range(500):
        img = phongview.render(scenes[i % 3], size=(160, 120) if i % 2 else (128, 96))
        assert img.shape[2] == 3
    grown = (_rss_kib() - before) / 1024
    assert grown < 20, "resident memory grew by %.1f MiB over 500 renders" % grown


def test_stats_and_probe_share_the_context_with_render():
    a = phongview.stats(CHAIN, size=(100, 80))
    b = phongview.stats(CHAIN, size=(100, 80))
    assert a["backend"] == b["backend"] in ("egl", "osmesa")
    assert b["timings_ms"]["context"] < 1000  # made current, not made again


def test_the_guides_example_runs(capsys):
    text = (ROOT / "docs" / "python.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    assert len(code.strip().splitlines()) == 5
    exec(compile(code, "docs/python.md", "exec"), {})
    total, terms = capsys.readouterr().out.split(" [", 1)
    assert float(total.strip("[]").split(",")[0]) > 0 and "(" in terms  # the sum, then each light's three terms


def test_a_process_forked_after_drawing_refuses_to_draw_and_still_reads():
    import os
    phongview.render(CHAIN, size=(32, 24))
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: report through the pipe, never return into pytest
        code = 1
        try:
            try:
                phongview.render(CHAIN, size=(32, 24))
            except phongview.ContextError as e:
                if "forked" in str(e) and phongview.normals(CHAIN)["faces"] == 3:
                    code = 0
        finally:
            os.write(w, bytes([code]))
            os._exit(0)
    os.close(w)
    got = os.read(r, 1)
    os.waitpid(pid, 0)
    assert got == b"\x00"
    np.testing.assert_array_equal(phongview.render(CHAIN, size=(32, 24)), phongview.render(CHAIN, size=(32, 24)))


def test_a_process_forked_before_drawing_draws():
    import subprocess
    import sys
    code = ("import multiprocessing as mp, phongview\n"
            "def f(_): return phongview.render(None, size=(16, 12)).sum()\n"
            "if __name__ == '__main__':\n"
            "    with mp.get_context('fork').Pool(2) as p: a = p.map(f, [0, 1])\n"
            "    assert a[0] == a[1] == phongview.render(None, size=(16, 12)).sum(), a\n"
            "    print('ok')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr
