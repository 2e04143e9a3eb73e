#!/usr/bin/env python3
"""Regenerates the speed figures of README "Speed": phongview against f3d.

End to end (whole process, 1280x720 PNG): the benchmark UV sphere written by
pv_make_mesh as OBJ, binary PLY and binary STL at each size, `phongview render`
and f3d run alternately RUNS times each under /usr/bin/time -v (wall clock and
peak RSS); medians, the ratios phongview/f3d, phongview's seconds per million
triangles and its --stats stages. Then phongview's scaling, alone: every size
from 1M on and the 20M-triangle PLY, visited once a round for RUNS rounds, so
that the seconds per million triangles between sizes are measured side by
side; the same spheres in quads against triangles; the refusal of a PLY header
claiming 21M faces, and the viewer's frame rate under Xvfb. Prints one Markdown table per part; --out also writes them to a file.

Usage: bench/bench_vs_f3d.py [--pv build/phongview] [--runs 3]
       [--sizes 10000,100000,1000000,4000000,10000000] [--formats obj,ply,stl]
       [--big 20000000] [--out table.md]
f3d (Debian's 1.3.1) and /usr/bin/time are installed with apt-get when missing.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def ensure_tools():
    missing = [p for p, b in (("f3d", "f3d"), ("time", "/usr/bin/time"), ("xvfb", "Xvfb"))
               if not shutil.which(b)]
    if missing:
        pkgs = {"f3d": "f3d", "time": "time", "xvfb": "xvfb"}
        subprocess.run(["apt-get", "install", "-y"] + [pkgs[m] for m in missing], check=True,
                       stdout=subprocess.DEVNULL)


def timed(cmd, env=None):
    """Runs cmd under /usr/bin/time -v: (wall s, peak RSS MiB, exit code, stdout)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as tf:
        p = subprocess.run(["/usr/bin/time", "-v", "-o", tf.name] + cmd, stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, env=env)
        wall = rss = None
        for line in open(tf.name):
            line = line.strip()
            if line.startswith("Elapsed (wall clock) time"):
                parts = line.rsplit(" ", 1)[1].split(":")
                wall = sum(float(x) * 60 ** i for i, x in enumerate(reversed(parts)))
            elif line.startswith("Maximum resident set size"):
                rss = int(line.rsplit(" ", 1)[1]) / 1024.0
    return wall, rss, p.returncode, p.stdout


def fmt_s(x):
    return f"{x:.2f}" if x >= 1 else f"{x:.3f}"


def mesh_path(make_mesh, folder, n, fmt):
    """The benchmark sphere of n triangles in folder, written once (under a temporary name, then renamed)."""
    path = os.path.join(folder, f"sphere_{n}.{fmt}")
    if not os.path.exists(path):
        os.makedirs(folder, exist_ok=True)
        subprocess.run([make_mesh, str(n), fmt, path + ".part"], check=True)
        os.replace(path + ".part", path)
    return path


def end_to_end(a, work, display_env, rows, stages):
    for fmt in a.formats:
        for n in a.sizes:
            path = mesh_path(a.make_mesh, a.meshes or work, n, fmt)
            subprocess.run(["cat", path], stdout=subprocess.DEVNULL, check=True)  # page cache for both
            pv, f3d, last_stats = [], [], None
            for _ in range(a.runs):
                w, r, rc, out = timed([a.pv, "render", path, "-o", os.path.join(work, "pv.png"), "--size",
                                       "1280x720", "--stats"])
                if rc != 0:
                    sys.exit(f"phongview failed on {path} (exit {rc})")
                pv.append((w, r))
                last_stats = json.loads(out)
                w, r, rc, _ = timed(["f3d", "--output=" + os.path.join(work, "f3d.png"), "--resolution=1280,720",
                                     path], env=display_env)
                if rc != 0:
                    sys.exit(f"f3d failed on {path} (exit {rc})")
                f3d.append((w, r))
            tris = last_stats["triangles"]
            med = lambda xs, i: statistics.median(x[i] for x in xs)
            ratio_t = statistics.median(p[0] / f[0] for p, f in zip(pv, f3d))
            ratio_m = statistics.median(p[1] / f[1] for p, f in zip(pv, f3d))
            rows.append((fmt, tris, med(pv, 0), med(pv, 1), med(f3d, 0), med(f3d, 1), ratio_t, ratio_m,
                         med(pv, 0) / (tris / 1e6)))
            t = last_stats["timings_ms"]
            not_sent = last_stats.get("not_sent", {})
            sent = tris - not_sent.get("back_faces", 0) - not_sent.get("no_pixel_centre", 0)
            stages.append((fmt, tris, t, last_stats["cull_back_faces"], sent))
            if not a.meshes:
                os.unlink(path)
            print(f"  {fmt} {tris}: pv {med(pv, 0):.3f} s {med(pv, 1):.0f} MiB, f3d {med(f3d, 0):.3f} s "
                  f"{med(f3d, 1):.0f} MiB, ratios {ratio_t:.3f} {ratio_m:.3f}", file=sys.stderr, flush=True)


def scaling(a, work):
    """phongview alone at each size from 1M on (for PLY also the --big one), format by format, in
    rounds that visit every size once (the order reversed every other round), so that the steps
    between sizes are measured side by side and the machine's drift is common to them. Returns the
    report's lines: the largest PLY, and each format's seconds per million triangles, step by step."""
    lines, spread = [], []
    for fmt in a.formats:
        sizes = [n for n in a.sizes if n >= 900000] + ([a.big] if fmt == "ply" and a.big else [])
        if len(sizes) < 2:
            continue
        paths = [mesh_path(a.make_mesh, a.meshes or work, n, fmt) for n in sizes]
        runs = {path: [] for path in paths}
        failed = {}
        for r in range(a.runs):
            for path in (paths if r % 2 == 0 else paths[::-1]):
                if path in failed:
                    continue
                w, rss, rc, so = timed([a.pv, "render", path, "-o", os.path.join(work, "pv.png"), "--stats"])
                if rc != 0:
                    failed[path] = rc
                    continue
                runs[path].append((w, rss, json.loads(so)["triangles"]))
        if not a.meshes:
            for path in paths:
                os.unlink(path)
        pts = []
        for n, path in zip(sizes, paths):
            if path in failed:
                lines.append(f"\n{fmt} {n:,} triangles: phongview failed (exit {failed[path]})")
                continue
            ws = [x[0] for x in runs[path]]
            pts.append((runs[path][0][2], statistics.median(ws), min(ws), max(ws),
                        statistics.median(x[1] for x in runs[path])))
        if fmt == "ply" and a.big and pts and sizes[-1] == a.big and paths[-1] not in failed:
            tris, w, lo, hi, rss = pts[-1]
            lines.append(f"\nLargest: {tris:,}-triangle binary PLY, phongview alone, median of {a.runs} runs: "
                         f"exit 0, {fmt_s(w)} s ({fmt_s(lo)}-{fmt_s(hi)}; {w / (tris / 1e6):.3f} s per M "
                         f"triangles), {rss:.0f} MiB peak")
        steps = [(b[1] - a_[1]) / ((b[0] - a_[0]) / 1e6) for a_, b in zip(pts, pts[1:])]
        if steps:
            ratio = f" (largest over smallest {max(steps) / min(steps):.2f})" if len(steps) > 1 and min(steps) > 0 else ""
            spread.append(f"{fmt} " + ", ".join(f"{t:,}: {fmt_s(w)} s" for t, w, *_ in pts) + "; steps " +
                          " / ".join(f"{x:.3f}" for x in steps) + ratio)
    if spread:
        lines.append(f"\nSeconds per million triangles added, step by step from 1M: phongview alone, median of "
                     f"{a.runs} rounds that visit every size of a format once: " + "; ".join(spread))
    return lines


def polygons(a, work):
    """The sphere of each size from 1M on as binary PLY, in triangles and in quads (pv_make_mesh's
    quads: the triangle pairs of its bands, the poles' fans left triangles), phongview alone,
    alternating RUNS times. Returns the report's lines: medians and the run-by-run ratios."""
    rows = []
    for n in [x for x in a.sizes if x >= 900000]:
        tri = mesh_path(a.make_mesh, a.meshes or work, n, "ply")
        quad = os.path.join(a.meshes or work, f"quads_{n}.ply")
        if not os.path.exists(quad):
            subprocess.run([a.make_mesh, str(n), "ply", quad + ".part", "quads"], check=True)
            os.replace(quad + ".part", quad)
        runs = {tri: [], quad: []}
        faces = {}
        for r in range(a.runs):
            for path in ((tri, quad) if r % 2 == 0 else (quad, tri)):
                w, rss, rc, so = timed([a.pv, "render", path, "-o", os.path.join(work, "pv.png"), "--stats"])
                if rc != 0:
                    sys.exit(f"phongview failed on {path} (exit {rc})")
                runs[path].append((w, rss))
                faces[path] = json.loads(so)["faces"]
        if not a.meshes:
            os.unlink(tri)
            os.unlink(quad)
        med = lambda path, i: statistics.median(x[i] for x in runs[path])
        ratio = lambda i: statistics.median(q[i] / t[i] for q, t in zip(runs[quad], runs[tri]))
        rows.append(f"| {n:,} | {faces[tri]:,} | {fmt_s(med(tri, 0))} | {med(tri, 1):.0f} | {faces[quad]:,} | "
                    f"{fmt_s(med(quad, 0))} | {med(quad, 1):.0f} | {ratio(0):.3f} | {ratio(1):.3f} |")
    if not rows:
        return []
    return [f"\nQuads against triangles: the same sphere as binary PLY, phongview alone, median of {a.runs} "
            "alternating runs; ratios are medians of the run-by-run ratios quads/triangles\n",
            "| triangles | triangle faces | s | MiB | quad faces | s | MiB | time ratio | memory ratio |",
            "|---|---|---|---|---|---|---|---|---|"] + rows


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--pv", default=os.path.join(here, "..", "build", "phongview"))
    ap.add_argument("--make-mesh", dest="make_mesh", default=None)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="10000,100000,1000000,4000000,10000000")
    ap.add_argument("--formats", default="obj,ply,stl")
    ap.add_argument("--big", type=int, default=20000000, help="triangles of the phongview-only PLY (0: none)")
    ap.add_argument("--fps-frames", type=int, default=120)
    ap.add_argument("--out", default=None)
    ap.add_argument("--meshes", default=None,
                    help="keep the generated meshes in this folder and reuse them (default: a temporary one)")
    a = ap.parse_args()
    a.sizes = [int(x) for x in a.sizes.split(",") if x]
    a.formats = [x for x in a.formats.split(",") if x]
    a.make_mesh = a.make_mesh or os.path.join(os.path.dirname(os.path.abspath(a.pv)), "bench", "pv_make_mesh")
    ensure_tools()
    work = tempfile.mkdtemp(prefix="pv_bench_")
    display = 77
    while os.path.exists(f"/tmp/.X{display}-lock"):
        display += 1
    xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    env = dict(os.environ, DISPLAY=f":{display}")
    time.sleep(1)
    out = []
    try:
        rows, stages = [], []
        end_to_end(a, work, env, rows, stages)
        out.append(f"End to end, 1280x720 PNG, median of {a.runs} alternating runs (wall clock, peak RSS "
                   "from /usr/bin/time -v); ratios are medians of the run-by-run ratios phongview/f3d\n")
        out.append("| format | triangles | phongview s | MiB | f3d 1.3.1 s | MiB | time ratio | memory ratio "
                   "| phongview s per M triangles | since the size above |")
        out.append("|---|---|---|---|---|---|---|---|---|---|")
        last = {}  # format -> (triangles, seconds) of its previous row
        for fmt, tris, ps, pm, fs, fm, rt, rm, spm in rows:
            # The marginal cost per million triangles, free of the fixed start-up.
            marginal = f"{(ps - last[fmt][1]) / ((tris - last[fmt][0]) / 1e6):.3f}" if fmt in last else "-"
            last[fmt] = (tris, ps)
            out.append(f"| {fmt} | {tris:,} | {fmt_s(ps)} | {pm:.0f} | {fmt_s(fs)} | {fm:.0f} | {rt:.3f} | "
                       f"{rm:.3f} | {spm:.3f} | {marginal} |")
        out.append("\nphongview's stages (render --stats of the last run, ms; analysis runs on a helper thread, "
                   "analysis_wait is what the frame waited for it; sent: the triangles uploaded, not_sent: "
                   "finding the ones the frame draws nothing of)\n")
        keys = ["load", "context", "normals", "not_sent", "upload", "analysis", "analysis_wait", "compile", "jit",
                "first_frame", "encode", "total"]
        out.append("| format | triangles | sent | " + " | ".join(keys) + " | culled | analysis/load |")
        out.append("|---|---|---|" + "---|" * len(keys) + "---|---|")
        for fmt, tris, t, culled, sent in stages:
            share = t["analysis"] / t["load"] if t["load"] > 0 else 0
            out.append(f"| {fmt} | {tris:,} | {sent:,} | " + " | ".join(f"{t.get(k, 0):.0f}" for k in keys) +
                       f" | {'yes' if culled else 'no'} | {share:.2f} |")
        out.extend(scaling(a, work))
        out.extend(polygons(a, work))
        huge = os.path.join(work, "huge.ply")
        with open(huge, "wb") as f:
            f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 10500000\nproperty float x\n"
                    b"property float y\nproperty float z\nelement face 21000000\n"
                    b"property list uchar int vertex_indices\nend_header\n")
            f.truncate(10500000 * 12 + 21000000 * 13 + 200)  # sparse: the size of the real thing
        w, r, rc, _ = timed([a.pv, "render", huge, "-o", os.path.join(work, "pv.png")])
        out.append(f"\nRefused: a PLY whose header claims 21,000,000 faces: exit {rc} in {w * 1000:.0f} ms "
                   f"(whole process), {r:.0f} MiB peak")
        if a.fps_frames:  # 0: no viewer frame count
            fps = []
            for label, scene in (("default scene", None), ("100k-triangle sphere", 100000)):
                cmd = [a.pv, "--size", "1280x720", "--frames", str(a.fps_frames), "--report-frames"]
                if scene:
                    path = os.path.join(work, "fps.obj")
                    subprocess.run([a.make_mesh, str(scene), "obj", path], check=True)
                    cmd.insert(1, path)
                p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                line = [x for x in p.stderr.splitlines() if "fps" in x]
                fps.append(f"{label}: {line[-1].split(' at ')[-1] if line else 'no rate (exit %d)' % p.returncode}")
            out.append("\nViewer under Xvfb, 1280x720 with the UI, " + str(a.fps_frames) + " frames: " + "; ".join(fps))
    finally:
        xvfb.terminate()
        shutil.rmtree(work, ignore_errors=True)
    text = "\n".join(out) + "\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
