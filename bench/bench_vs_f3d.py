#!/usr/bin/env python3
"""phongview against f3d, end to end, and phongview's scaling: the figures of docs/performance.md.

End to end (whole process, 1280x720 PNG): the benchmark UV sphere written by
pv_make_mesh as OBJ, binary PLY and binary STL at each size, `phongview render`
and f3d run alternately RUNS times each under /usr/bin/time -v (wall clock and
peak RSS); medians, the ratios phongview/f3d, phongview's seconds per million
triangles and its --stats stages. Then phongview's scaling, alone: every size
from 1M on and the 20M-triangle PLY, visited once a round for RUNS rounds, so
that the seconds per million triangles between sizes are measured side by
side; the same spheres in quads against triangles; the refusal of a PLY header
claiming 21M faces, and the viewer's frame rate under Xvfb.

Prints one Markdown table per part; --out also writes them to a file, and
--write-docs writes the whole page docs/performance.md (the machine, the date,
the tables and the targets), replacing what was there. --json keeps the raw
results, and --from-json writes the tables and the page again from such a file
without measuring anything.

Usage: bench/bench_vs_f3d.py [--pv build/phongview] [--runs 3]
       [--sizes 10000,100000,1000000,4000000,10000000] [--formats obj,ply,stl]
       [--big 20000000] [--meshes DIR] [--no-f3d] [--fps-frames 120]
       [--out table.md] [--json results.json] [--write-docs docs/performance.md]
       bench/bench_vs_f3d.py --from-json results.json --write-docs docs/performance.md
f3d (Debian's package), Xvfb and /usr/bin/time are installed with apt-get when
missing and the script runs as root; otherwise it names what is missing and stops.
"""
import argparse
import datetime
import json
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

PAGE = "docs/performance.md"


def ensure_tools(need_f3d, need_xvfb):
    """The programs the run needs, installed with apt-get where that is possible; exits naming
    what is still missing."""
    wanted = [("time", "/usr/bin/time")]
    if need_f3d:
        wanted.append(("f3d", "f3d"))
    if need_xvfb:
        wanted.append(("xvfb", "Xvfb"))
    missing = [pkg for pkg, binary in wanted if not shutil.which(binary)]
    if missing and shutil.which("apt-get") and os.geteuid() == 0:
        print(f"bench_vs_f3d: installing {' '.join(missing)} with apt-get", file=sys.stderr, flush=True)
        subprocess.run(["apt-get", "install", "-y"] + missing, stdout=subprocess.DEVNULL)
    missing = [pkg for pkg, binary in wanted if not shutil.which(binary)]
    if missing:
        hint = (" f3d is the program phongview is compared with: install the Debian package f3d, or pass "
                "--no-f3d to measure phongview alone." if "f3d" in missing else "")
        sys.exit(f"bench_vs_f3d: not installed: {', '.join(missing)} (Debian packages; apt-get install "
                 f"{' '.join(missing)} as root).{hint}")


def timed(cmd, env=None):
    """Runs cmd under /usr/bin/time -v: (wall s, peak RSS MiB, exit code, stdout). The wall time is
    measured here around the whole process (time -v prints it to 10 ms only); time -v gives the peak RSS."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as tf:
        start = time.perf_counter()
        p = subprocess.run(["/usr/bin/time", "-v", "-o", tf.name] + cmd, stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, env=env)
        wall = time.perf_counter() - start
        rss = None
        for line in open(tf.name):
            line = line.strip()
            if line.startswith("Maximum resident set size"):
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


def machine(gl, f3d):
    """The machine the run measured: CPUs, CPU model, memory, the GL driver phongview ran on."""
    model = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = None
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal:"):
                mem = round(int(line.split()[1]) / 1024 ** 2, 1)
    except OSError:
        pass
    return {"cpus": os.cpu_count(), "cpu": model, "memory_gib": mem, "gl": gl, "f3d": f3d}


def f3d_version():
    try:
        out = subprocess.run(["f3d", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=60).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    for line in out.splitlines():
        words = line.lower().replace(",", " ").split()
        if "f3d" in words or "version" in words:
            for w in words:
                if w[:1].isdigit():
                    return w
    return None


def end_to_end(a, work, display_env, res):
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
                if a.no_f3d:
                    continue
                w, r, rc, _ = timed(["f3d", "--output=" + os.path.join(work, "f3d.png"), "--resolution=1280,720",
                                     path], env=display_env)
                if rc != 0:
                    sys.exit(f"f3d failed on {path} (exit {rc})")
                f3d.append((w, r))
            res["machine"]["gl"] = last_stats.get("gl", res["machine"]["gl"])
            tris = last_stats["triangles"]
            med = lambda xs, i: statistics.median(x[i] for x in xs)
            row = {"format": fmt, "triangles": tris, "pv_s": med(pv, 0), "pv_mib": med(pv, 1),
                   "f3d_s": None, "f3d_mib": None, "time_ratio": None, "memory_ratio": None}
            if f3d:
                row.update(f3d_s=med(f3d, 0), f3d_mib=med(f3d, 1),
                           time_ratio=statistics.median(p[0] / f[0] for p, f in zip(pv, f3d)),
                           memory_ratio=statistics.median(p[1] / f[1] for p, f in zip(pv, f3d)))
            res["end_to_end"].append(row)
            t = last_stats["timings_ms"]
            not_sent = last_stats.get("not_sent", {})
            sent = tris - not_sent.get("back_faces", 0) - not_sent.get("no_pixel_centre", 0)
            res["stages"].append({"format": fmt, "triangles": tris, "sent": sent, "timings_ms": t,
                                  "culled": bool(last_stats["cull_back_faces"]),
                                  "analysis_share": t["analysis"] / t["load"] if t.get("load", 0) > 0 else 0})
            if not a.meshes:
                os.unlink(path)
            ratios = f", ratios {row['time_ratio']:.3f} {row['memory_ratio']:.3f}" if f3d else ""
            print(f"  {fmt} {tris}: pv {row['pv_s']:.3f} s {row['pv_mib']:.0f} MiB{ratios}", file=sys.stderr,
                  flush=True)


def scaling(a, work, res):
    """phongview alone at each size from 1M on (for PLY also the --big one), format by format, in
    rounds that visit every size once (the order reversed every other round), so that the steps
    between sizes are measured side by side and the machine's drift is common to them."""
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
        entry = {"format": fmt, "points": [], "failed": []}
        for n, path in zip(sizes, paths):
            if path in failed:
                entry["failed"].append({"triangles": n, "exit": failed[path]})
                continue
            ws = [x[0] for x in runs[path]]
            entry["points"].append({"triangles": runs[path][0][2], "s": statistics.median(ws), "min": min(ws),
                                    "max": max(ws), "mib": statistics.median(x[1] for x in runs[path]),
                                    "big": n == a.big and fmt == "ply"})
        res["scaling"].append(entry)


def polygons(a, work, res):
    """The sphere of each size from 1M on as binary PLY, in triangles and in quads (pv_make_mesh's
    quads: the triangle pairs of its bands, the poles' fans left triangles), phongview alone,
    alternating RUNS times: medians and the run-by-run ratios."""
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
        res["quads"].append({"triangles": n, "triangle_faces": faces[tri], "triangle_s": med(tri, 0),
                             "triangle_mib": med(tri, 1), "quad_faces": faces[quad], "quad_s": med(quad, 0),
                             "quad_mib": med(quad, 1), "time_ratio": ratio(0), "memory_ratio": ratio(1)})


def refusal(a, work, res):
    huge = os.path.join(work, "huge.ply")
    with open(huge, "wb") as f:
        f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 10500000\nproperty float x\n"
                b"property float y\nproperty float z\nelement face 21000000\n"
                b"property list uchar int vertex_indices\nend_header\n")
        f.truncate(10500000 * 12 + 21000000 * 13 + 200)  # sparse: the size of the real thing
    w, r, rc, _ = timed([a.pv, "render", huge, "-o", os.path.join(work, "pv.png")])
    res["refused"] = {"exit": rc, "ms": w * 1000, "mib": r}


def viewer_rates(a, work, env, res):
    rates = []
    for label, scene in (("default scene", None), ("100k-triangle sphere", 100000)):
        cmd = [a.pv, "--size", "1280x720", "--frames", str(a.fps_frames), "--report-frames"]
        if scene:
            path = os.path.join(work, "fps.obj")
            subprocess.run([a.make_mesh, str(scene), "obj", path], check=True)
            cmd.insert(1, path)
        p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        line = [x for x in p.stderr.splitlines() if "fps" in x]
        rates.append([label, line[-1].split(" at ")[-1] if line else "no rate (exit %d)" % p.returncode])
    res["viewer"] = {"frames": a.fps_frames, "rates": rates}


def measure(a):
    need_xvfb = not a.no_f3d or a.fps_frames > 0
    ensure_tools(not a.no_f3d, need_xvfb)
    for what, path in (("phongview", a.pv), ("pv_make_mesh", a.make_mesh)):
        if not os.access(path, os.X_OK):
            sys.exit(f"bench_vs_f3d: {what} not found at {path} (build it: scripts/build.sh)")
    res = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "command": "bench/bench_vs_f3d.py " + " ".join(shlex.quote(x) for x in sys.argv[1:]),
           "runs": a.runs, "machine": machine(None, None if a.no_f3d else f3d_version()),
           "end_to_end": [], "stages": [], "scaling": [], "quads": [], "refused": None, "viewer": None}
    work = tempfile.mkdtemp(prefix="pv_bench_")
    xvfb, env = None, dict(os.environ)
    if need_xvfb:
        display = 77
        while os.path.exists(f"/tmp/.X{display}-lock"):
            display += 1
        xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        env["DISPLAY"] = f":{display}"
        time.sleep(1)
    try:
        end_to_end(a, work, env, res)
        scaling(a, work, res)
        polygons(a, work, res)
        refusal(a, work, res)
        if a.fps_frames:  # 0: no viewer frame count
            viewer_rates(a, work, env, res)
    finally:
        if xvfb:
            xvfb.terminate()
        shutil.rmtree(work, ignore_errors=True)
    return res


# The Markdown: the tables (stdout and --out) and the page around them (--write-docs).

def opt(x, f):
    return "-" if x is None else f(x)


def end_to_end_table(r):
    f3d = f"f3d {r['machine']['f3d']}" if r["machine"].get("f3d") else "f3d"
    out = [f"End to end, 1280x720 PNG, median of {r['runs']} alternating runs (wall clock, peak RSS from "
           "/usr/bin/time -v); ratios are medians of the run-by-run ratios phongview/f3d\n",
           f"| format | triangles | phongview s | MiB | {f3d} s | MiB | time ratio | memory ratio "
           "| phongview s per M triangles | since the size above |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    last = {}  # format -> (triangles, seconds) of its previous row
    for e in r["end_to_end"]:
        fmt, tris, ps = e["format"], e["triangles"], e["pv_s"]
        # The marginal cost per million triangles, free of the fixed start-up.
        marginal = f"{(ps - last[fmt][1]) / ((tris - last[fmt][0]) / 1e6):.3f}" if fmt in last else "-"
        last[fmt] = (tris, ps)
        out.append(f"| {fmt} | {tris:,} | {fmt_s(ps)} | {e['pv_mib']:.0f} | {opt(e['f3d_s'], fmt_s)} | "
                   f"{opt(e['f3d_mib'], lambda x: f'{x:.0f}')} | {opt(e['time_ratio'], lambda x: f'{x:.3f}')} | "
                   f"{opt(e['memory_ratio'], lambda x: f'{x:.3f}')} | {ps / (tris / 1e6):.3f} | {marginal} |")
    return out


STAGE_KEYS = ["load", "context", "normals", "not_sent", "upload", "analysis", "analysis_wait", "compile", "jit",
              "first_frame", "encode", "total"]


def stages_table(r):
    out = ["phongview's stages (render --stats of the last run, ms; analysis runs on a thread of its own, "
           "analysis_wait is what the frame waited for it; sent: the triangles uploaded, not_sent: "
           "finding the ones the frame draws nothing of)\n",
           "| format | triangles | sent | " + " | ".join(STAGE_KEYS) + " | culled | analysis/load |",
           "|---|---|---|" + "---|" * len(STAGE_KEYS) + "---|---|"]
    for s in r["stages"]:
        t = s["timings_ms"]
        out.append(f"| {s['format']} | {s['triangles']:,} | {s['sent']:,} | " +
                   " | ".join(f"{t.get(k, 0):.0f}" for k in STAGE_KEYS) +
                   f" | {'yes' if s['culled'] else 'no'} | {s['analysis_share']:.2f} |")
    return out


def steps_of(entry):
    pts = entry["points"]
    return [(b["s"] - a["s"]) / ((b["triangles"] - a["triangles"]) / 1e6) for a, b in zip(pts, pts[1:])]


def scaling_lines(r):
    out, spread = [], []
    for entry in r["scaling"]:
        for f in entry["failed"]:
            out.append(f"{entry['format']} {f['triangles']:,} triangles: phongview failed (exit {f['exit']})")
        big = [p for p in entry["points"] if p.get("big")]
        if big:
            p = big[0]
            out.append(f"Largest: {p['triangles']:,}-triangle binary PLY, phongview alone, median of {r['runs']} "
                       f"runs: exit 0, {fmt_s(p['s'])} s ({fmt_s(p['min'])}-{fmt_s(p['max'])}; "
                       f"{p['s'] / (p['triangles'] / 1e6):.3f} s per M triangles), {p['mib']:.0f} MiB peak")
        steps = steps_of(entry)
        if steps:
            ratio = (f" (largest over smallest {max(steps) / min(steps):.2f})"
                     if len(steps) > 1 and min(steps) > 0 else "")
            spread.append(f"{entry['format']} " + ", ".join(f"{p['triangles']:,}: {fmt_s(p['s'])} s"
                                                             for p in entry["points"]) +
                          "; steps " + " / ".join(f"{x:.3f}" for x in steps) + ratio)
    if spread:
        out.append(f"Seconds per million triangles added, step by step from 1M: phongview alone, median of "
                   f"{r['runs']} rounds that visit every size of a format once: " + "; ".join(spread))
    return out


def quads_table(r):
    if not r["quads"]:
        return []
    out = [f"Quads against triangles: the same sphere as binary PLY, phongview alone, median of {r['runs']} "
           "alternating runs; ratios are medians of the run-by-run ratios quads/triangles\n",
           "| triangles | triangle faces | s | MiB | quad faces | s | MiB | time ratio | memory ratio |",
           "|---|---|---|---|---|---|---|---|---|"]
    for q in r["quads"]:
        out.append(f"| {q['triangles']:,} | {q['triangle_faces']:,} | {fmt_s(q['triangle_s'])} | "
                   f"{q['triangle_mib']:.0f} | {q['quad_faces']:,} | {fmt_s(q['quad_s'])} | {q['quad_mib']:.0f} | "
                   f"{q['time_ratio']:.3f} | {q['memory_ratio']:.3f} |")
    return out


def refused_line(r):
    x = r.get("refused")
    if not x:
        return []
    return [f"Refused: a PLY whose header claims 21,000,000 faces: exit {x['exit']} in {x['ms']:.0f} ms "
            f"(whole process), {x['mib']:.0f} MiB peak"]


def viewer_line(r):
    v = r.get("viewer")
    if not v:
        return []
    return [f"Viewer under Xvfb, 1280x720 with the UI, {v['frames']} frames: " +
            "; ".join(f"{label}: {rate}" for label, rate in v["rates"])]


def tables(r):
    """Every part's caption and table, as the script prints them."""
    parts = ([end_to_end_table(r), stages_table(r)] + [[x] for x in scaling_lines(r)] + [quads_table(r)] +
             [refused_line(r), viewer_line(r)])
    return "\n\n".join("\n".join(p) for p in parts if p) + "\n"


def targets(r):
    """The targets and how this run stands against them: (target, measured, verdict) rows."""
    rows = []
    big_rows = [e for e in r["end_to_end"] if 900000 <= e["triangles"] <= 11000000]
    for key, limit, what in (("time_ratio", 0.25, "phongview/f3d wall time <= 0.25"),
                             ("memory_ratio", 0.5, "phongview/f3d peak memory <= 0.5")):
        got = [e for e in big_rows if e[key] is not None]
        if got:
            worst = max(got, key=lambda e: e[key])
            rows.append((f"{what} at 1M, 4M and 10M triangles, every format",
                         f"worst {worst[key]:.3f} ({worst['format']} {worst['triangles']:,})",
                         "met" if worst[key] <= limit else "missed"))
        else:
            rows.append((f"{what} at 1M, 4M and 10M triangles, every format", "not measured", "-"))
    spreads = []
    for entry in r["scaling"]:
        steps = steps_of(entry)
        if len(steps) > 1 and min(steps) > 0:
            spreads.append((entry["format"], max(steps) / min(steps)))
    if spreads:
        missed = [f for f, s in spreads if s > 1.25]
        rows.append(("seconds per million triangles constant within 25% from 1M to 20M (largest step over "
                     "smallest <= 1.25)", ", ".join(f"{f} {s:.2f}" for f, s in spreads),
                     "met" if not missed else "missed: " + ", ".join(missed)))
    big = [p for e in r["scaling"] for p in e["points"] if p.get("big")]
    failed_big = [f for e in r["scaling"] if e["format"] == "ply" for f in e["failed"]
                  if f["triangles"] >= 19000000]
    if big or failed_big:
        rows.append(("the 20M-triangle binary PLY renders in one process",
                     f"exit 0, {fmt_s(big[0]['s'])} s, {big[0]['mib']:.0f} MiB" if big else
                     f"exit {failed_big[0]['exit']}", "met" if big else "missed"))
    x = r.get("refused")
    if x:
        rows.append(("a header claiming 21M faces refused (exit 2) under 20 MiB",
                     f"exit {x['exit']}, {x['ms']:.0f} ms, {x['mib']:.0f} MiB",
                     "met" if x["exit"] == 2 and x["mib"] < 20 else "missed"))
    if r["quads"]:
        ts = [q["time_ratio"] for q in r["quads"]]
        ms = [q["memory_ratio"] for q in r["quads"]]
        rows.append(("quads at the triangle path's speed", f"time {min(ts):.3f}-{max(ts):.3f}, memory "
                     f"{min(ms):.3f}-{max(ms):.3f} of the triangles'", "see the table"))
    return rows


def page(r):
    """docs/performance.md, whole: what was run where and when, what each table measures, the targets,
    the tables."""
    m = r["machine"]
    mem = f", {m['memory_gib']} GiB of memory" if m.get("memory_gib") else ""
    lines = [
        "# Performance",
        "",
        "<!-- Written whole by bench/bench_vs_f3d.py --write-docs docs/performance.md; change the template",
        "     in that script, not this page. -->",
        "",
        "phongview against f3d (Debian's package), end to end, and phongview's own scaling with the size of",
        "the mesh: the latest run of `bench/bench_vs_f3d.py`, which rewrites this page whole each time.",
        "",
        "## The run",
        "",
        f"- Date: {r['date']}",
        f"- Machine: {m['cpus']} CPUs ({m['cpu']}){mem}",
        f"- GL: {m['gl'] or 'unknown'}",
        f"- f3d: {m['f3d'] or 'not measured (--no-f3d)'}",
        f"- Command: `{r['command']}`",
        "",
        "Every comparison alternates the two commands run by run, so that the machine's drift falls on both;",
        "times and memory are of the whole process (`/usr/bin/time -v`: wall clock to 10 ms, peak RSS). The",
        "meshes are the benchmark UV sphere of `build/bench/pv_make_mesh` (OBJ, binary PLY, binary STL),",
        "read from the page cache.",
        "",
        "## Targets",
        "",
        "| target | this run | |",
        "|---|---|---|",
    ]
    lines += [f"| {t} | {got} | {verdict} |" for t, got, verdict in targets(r)]
    lines += [
        "",
        "The frame grows with the mesh only until it draws about as many triangles as the sphere covers",
        "pixels (`sent` in the stages table: from about 4M triangles at 1280x720), so the step from 1M to 4M",
        "holds the frame's growth and the later steps only the load; the wall times are to 10 ms, about",
        "0.002 s per million triangles on the later steps. The scaling line gives every step, so a ratio",
        "over 1.25 can be read: a dearer first step is the frame reaching that bound, a dearer later step",
        "would be growth faster than linear.",
        "",
        "## What each table measures",
        "",
        "- **End to end**: `phongview render MESH -o out.png --size 1280x720` against f3d writing the same",
        "  image (under Xvfb), alternating; the last two columns are phongview's seconds per million",
        "  triangles and its marginal cost, the seconds per million triangles added since the size above,",
        "  free of the fixed start-up.",
        "- **Stages**: where phongview's time went in the last run of each mesh, from `render --stats`",
        "  ([guide/command-line.md](guide/command-line.md)); `culled` says whether back faces were",
        "  culled, `analysis/load` what the effect analysis cost against the load.",
        "- **Scaling**: phongview alone at every size from 1M on (for PLY also the 20M-triangle sphere),",
        "  in rounds that visit each size of a format once, the order reversed every other round; the",
        "  steps are the seconds per million triangles added from one size to the next.",
        "- **Quads against triangles**: the same spheres with each band's triangle pairs as quads, against",
        "  the triangles, alternating.",
        "- **Refused**: a PLY whose header claims 21M faces, refused before anything of that size is",
        "  allocated.",
        "- **Viewer**: the window under Xvfb with the UI, frames per second over a fixed number of frames.",
        "",
        "## Tables",
        "",
    ]
    lines += tables(r).rstrip("\n").split("\n")
    lines += [
        "",
        "## Other benchmarks",
        "",
        "These print their results and are not recorded here:",
        "",
        "    build/bench/pv_bench_gl      # frames: legacy fixed function against phongview, specialisation, chunks, uploads, shadows",
        "    build/bench/pv_bench_core    # normals, flat buffers, mesh import (PV_BENCH_MESHES=DIR for the readers' threads)",
        "    build/bench/pv_analysis_time MESH    # the effect analysis alone, wall and CPU ms",
        "    bench/ab_binaries.py OLD/phongview build/phongview --sizes 1000000,4000000   # two builds, alternating",
        "    phongview bench --out docs   # accuracy against cost: docs/accuracy.md",
        "",
    ]
    return "\n".join(lines)


# Other benchmarks write sections of their own into the page, between these markers; this script keeps
# them when it rewrites the page, and each of them rewrites its own section whole.
SECTION_RE = re.compile(r"<!-- section (?P<name>[a-z_]+) -->\n.*?<!-- end section (?P=name) -->\n", re.S)


def section(name, text):
    return f"<!-- section {name} -->\n{text.rstrip()}\n<!-- end section {name} -->\n"


def kept_sections(path):
    """The other benchmarks' sections of the page at path, as they stand (none when it does not exist)."""
    try:
        return [m.group(0) for m in SECTION_RE.finditer(open(path).read())]
    except OSError:
        return []


def write_section(path, name, text):
    """Rewrites the section name of the page at path whole (appended when the page has none yet)."""
    page_text = open(path).read()
    new = section(name, text)
    found = [m for m in SECTION_RE.finditer(page_text) if m.group("name") == name]
    if found:
        m = found[0]
        page_text = page_text[:m.start()] + new + page_text[m.end():]
    else:
        page_text = page_text.rstrip("\n") + "\n\n" + new
    write_whole(path, page_text)


def write_whole(path, text):
    """Writes path whole: a temporary file beside it, renamed over it once every byte is written."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".performance.", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pv", default=os.path.join(here, "..", "build", "phongview"))
    ap.add_argument("--make-mesh", dest="make_mesh", default=None)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="10000,100000,1000000,4000000,10000000")
    ap.add_argument("--formats", default="obj,ply,stl")
    ap.add_argument("--big", type=int, default=20000000, help="triangles of the phongview-only PLY (0: none)")
    ap.add_argument("--fps-frames", type=int, default=120, help="viewer frames to count (0: none)")
    ap.add_argument("--no-f3d", action="store_true", help="measure phongview alone (f3d's columns stay empty)")
    ap.add_argument("--out", default=None, help="also write the tables to this file")
    ap.add_argument("--json", default=None, help="also write the raw results to this file")
    ap.add_argument("--from-json", dest="from_json", default=None,
                    help="measure nothing: the tables and the page from results written by --json")
    ap.add_argument("--write-docs", dest="write_docs", default=None, metavar="PAGE",
                    help=f"write the whole performance page ({PAGE}) from this run")
    ap.add_argument("--meshes", default=None,
                    help="keep the generated meshes in this folder and reuse them (default: a temporary one)")
    a = ap.parse_args()
    a.sizes = [int(x) for x in a.sizes.split(",") if x]
    a.formats = [x for x in a.formats.split(",") if x]
    a.make_mesh = a.make_mesh or os.path.join(os.path.dirname(os.path.abspath(a.pv)), "bench", "pv_make_mesh")
    if a.from_json:
        with open(a.from_json) as f:
            res = json.load(f)
    else:
        res = measure(a)
    text = tables(res)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
            f.write("\n")
    if a.write_docs:
        kept = kept_sections(a.write_docs)
        write_whole(a.write_docs, page(res) + "".join("\n" + k for k in kept))
        print(f"bench_vs_f3d: wrote {a.write_docs}", file=sys.stderr)


if __name__ == "__main__":
    main()
