#!/usr/bin/env python3
"""Two phongview binaries side by side: `render` of the benchmark sphere in each
format and size, A and B alternating RUNS times, under /usr/bin/time -v.
Prints a Markdown table of medians and the median run-by-run ratios B/A, with
both binaries' --stats load stage.

Usage: bench/ab_binaries.py A_BINARY B_BINARY [--runs 3] [--sizes 1000000]
       [--formats obj,ply,stl] [--make-mesh build/bench/pv_make_mesh]
Formats stl-shuffled (the binary STL's facets in a random order) and stl-ascii
are written by pv_make_mesh as sphere_N_shuffled.stl and sphere_N_ascii.stl.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_vs_f3d import fmt_s, mesh_path, timed  # noqa: E402


def sphere_path(make_mesh, folder, n, fmt):
    """mesh_path's sphere, or for a variant such as stl-ascii sphere_N_ascii.stl (written once)."""
    if "-" not in fmt:
        return mesh_path(make_mesh, folder, n, fmt)
    ext, kind = fmt.split("-", 1)
    path = os.path.join(folder, f"sphere_{n}_{kind}.{ext}")
    if not os.path.exists(path):
        os.makedirs(folder, exist_ok=True)
        subprocess.run([make_mesh, str(n), fmt, path + ".part"], check=True)
        os.replace(path + ".part", path)
    return path


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="1000000")
    ap.add_argument("--formats", default="obj,ply,stl")
    ap.add_argument("--make-mesh", dest="make_mesh",
                    default=os.path.join(here, "..", "build", "bench", "pv_make_mesh"))
    ap.add_argument("--meshes", default=None,
                    help="keep the generated meshes in this folder and reuse them (default: a temporary one)")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="pv_ab_")
    print(f"A = {a.a}, B = {a.b}; median of {a.runs} alternating runs, 1280x720 PNG; ratio = median of B/A\n")
    print("| format | triangles | A s | A MiB | A load ms | B s | B MiB | B load ms | time B/A | memory B/A |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for fmt in a.formats.split(","):
        for n in [int(x) for x in a.sizes.split(",")]:
            path = sphere_path(a.make_mesh, a.meshes or work, n, fmt)
            res = {"a": [], "b": []}
            load = {"a": [], "b": []}
            tris = 0
            for _ in range(a.runs):
                for k in ("a", "b"):
                    w, r, rc, out = timed([getattr(a, k), "render", path, "-o", os.path.join(work, "o.png"),
                                           "--stats"])
                    if rc != 0:
                        sys.exit(f"{getattr(a, k)} failed on {path} (exit {rc})")
                    st = json.loads(out)
                    tris = st["triangles"]
                    res[k].append((w, r))
                    load[k].append(st["timings_ms"]["load"])
            if not a.meshes:
                os.unlink(path)
            med = lambda k, i: statistics.median(x[i] for x in res[k])
            rt = statistics.median(b[0] / x[0] for x, b in zip(res["a"], res["b"]))
            rm = statistics.median(b[1] / x[1] for x, b in zip(res["a"], res["b"]))
            print(f"| {fmt} | {tris:,} | {fmt_s(med('a', 0))} | {med('a', 1):.0f} | "
                  f"{statistics.median(load['a']):.0f} | {fmt_s(med('b', 0))} | {med('b', 1):.0f} | "
                  f"{statistics.median(load['b']):.0f} | {rt:.3f} | {rm:.3f} |", flush=True)
    shutil.rmtree(work)  # the meshes went as they were measured; the last image is left


if __name__ == "__main__":
    main()
