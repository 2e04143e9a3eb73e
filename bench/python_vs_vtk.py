#!/usr/bin/env python3
"""phongview.render of a large mesh given as numpy arrays, to a numpy image,
against VTK's offscreen render of the same arrays (vtkPolyData, a render
window with offscreen rendering, vtkWindowToImageFilter), and Open3D's when
python3-open3d is installed, side by side in one run, alternating which goes
first (docs/python.md, Speed).

Each render runs in a process of its own, which loads the arrays (.npy), times
the render from the arrays to the image array, and exits; this process
measures each child's wall time and peak resident memory (os.wait4's
ru_maxrss), so both pay their own imports and their first frame, as a script
that renders one image does.

    flock /tmp/pv-cpu.lock /usr/bin/python3 bench/python_vs_vtk.py [--triangles 1000000]
        [--size 1280x720] [--rounds 5] [--json OUT.json]

Needs the module built (build/python, or PYTHONPATH), Debian's python3-vtk9
(apt-get install python3-vtk9: it is not among phongview's own packages)
and Xvfb (xvfb): Debian's VTK (and Open3D) draw through GLX, so their
children get an X server of their own here, started once for the run;
phongview's draw without one (EGL). All draw on the same Mesa llvmpipe.
"""
import argparse
import datetime
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_vs_f3d import write_section  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD_PYTHON = os.path.join(HERE, "..", "build", "python")


def torus(triangles):
    """A closed torus of about `triangles` triangles: an R x C grid of quads, two triangles each."""
    import numpy as np
    rings = max(3, int(round((triangles / 4) ** 0.5)))
    cols = max(3, triangles // (2 * rings))
    u = np.linspace(0, 2 * np.pi, rings, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, cols, endpoint=False)[None, :]
    x = (1 + 0.35 * np.cos(v)) * np.cos(u)
    y = (1 + 0.35 * np.cos(v)) * np.sin(u)
    z = 0.35 * np.sin(v) * np.ones_like(u)
    vertices = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(rings), np.arange(cols), indexing="ij")
    a = i * cols + j
    b = ((i + 1) % rings) * cols + j
    c = ((i + 1) % rings) * cols + (j + 1) % cols
    d = i * cols + (j + 1) % cols
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return vertices, faces.astype(np.int64)


# ---- The children: load the arrays, render them, report the render's time.

def child_phongview(vertices, faces, width, height):
    import phongview
    t0 = time.perf_counter()
    img = phongview.render(phongview.mesh(vertices, faces), size=(width, height))
    return time.perf_counter() - t0, img


def child_vtk(vertices, faces, width, height):
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
    t0 = time.perf_counter()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(vertices, deep=False))
    cells = vtk.vtkCellArray()
    offsets = np.arange(0, faces.size + 1, 3, dtype=np.int64)
    connectivity = faces.reshape(-1)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=False), numpy_to_vtkIdTypeArray(connectivity, deep=False))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(cells)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(poly)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer = vtk.vtkRenderer()
    renderer.AddActor(actor)
    renderer.ResetCamera()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    out = grab.GetOutput()
    w, h, _ = out.GetDimensions()
    img = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[::-1]  # row 0 at the top
    return time.perf_counter() - t0, img


def child_open3d(vertices, faces, width, height):
    import numpy as np
    import open3d as o3d
    t0 = time.perf_counter()
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices), o3d.utility.Vector3iVector(faces))
    mesh.compute_vertex_normals()  # the legacy visualizer lights a mesh by its normals
    vis = o3d.visualization.Visualizer()
    if not vis.create_window(width=width, height=height, visible=False):
        raise SystemExit("open3d: no window")
    vis.add_geometry(mesh)
    shot = np.asarray(vis.capture_screen_float_buffer(do_render=True))
    img = np.round(shot * 255).astype(np.uint8)
    seconds = time.perf_counter() - t0
    vis.destroy_window()
    return seconds, img


CHILDREN = {"phongview": child_phongview, "vtk": child_vtk, "open3d": child_open3d}


def run_child(args):
    import numpy as np
    width, height = map(int, args.size.split("x"))
    vertices = np.load(os.path.join(args.mesh, "vertices.npy"))
    faces = np.load(os.path.join(args.mesh, "faces.npy"))
    seconds, img = CHILDREN[args.child](vertices, faces, width, height)
    covered = float((img != img[0, 0]).any(axis=-1).mean())  # the share of pixels not the background's
    print(json.dumps({"render_s": seconds, "shape": list(img.shape), "covered": covered}))


# ---- The parent.

def measure_child(tool, mesh_dir, size, env):
    cmd = [sys.executable, os.path.abspath(__file__), "--child", tool, "--mesh", mesh_dir, "--size", size]
    out_file = tempfile.TemporaryFile()
    err_file = tempfile.TemporaryFile()
    t0 = time.perf_counter()
    pid = os.posix_spawn(cmd[0], cmd, env, file_actions=[
        (os.POSIX_SPAWN_DUP2, out_file.fileno(), 1), (os.POSIX_SPAWN_DUP2, err_file.fileno(), 2)])
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t0
    out_file.seek(0)
    err_file.seek(0)
    out, err = out_file.read().decode(), err_file.read().decode()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit("%s failed (status %d):\n%s" % (tool, os.waitstatus_to_exitcode(status), err[-3000:]))
    result = json.loads(out.strip().splitlines()[-1])
    result.update(wall_s=wall, peak_mib=usage.ru_maxrss / 1024)
    return result


def start_xvfb():
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise SystemExit("Xvfb not found: apt-get install xvfb (Debian's VTK draws through an X server)")
    for n in range(97, 120):
        if not os.path.exists("/tmp/.X11-unix/X%d" % n) and not os.path.exists("/tmp/.X%d-lock" % n):
            proc = subprocess.Popen([xvfb, ":%d" % n, "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(100):
                if os.path.exists("/tmp/.X11-unix/X%d" % n):
                    return proc, ":%d" % n
                time.sleep(0.05)
            proc.kill()
    raise SystemExit("could not start Xvfb")


# The targets: phongview.render at most this share of VTK's wall time and of its peak memory.
TARGET_WALL, TARGET_MEMORY = 0.25, 0.5
NAMES = {"phongview": "`phongview.render`", "vtk": "VTK", "open3d": "Open3D"}


def docs_section(triangles, vertices, size, rounds, med, ratio):
    """This benchmark's section of docs/performance.md: the run, its medians, the targets judged."""
    from bench_vs_f3d import machine

    m = machine(None, None)
    lines = [
        "## The Python module against VTK and Open3D",
        "",
        "`bench/python_vs_vtk.py --write-docs docs/performance.md` rewrites this section whole. A torus of",
        f"{triangles:,} triangles ({vertices:,} vertices) given as numpy arrays, rendered at {size} to a numpy",
        "image, each render a process of its own, alternating, {} rounds; medians. Run on {}, {} CPUs ({}), {}."
        .format(rounds, datetime.date.today().isoformat(), m["cpus"], m["cpu"], sys.executable),
        "How each tool is driven: [python.md](python.md#speed).",
        "",
        "| | process wall s | render s (arrays to image) | peak MiB |",
        "|---|---|---|---|",
    ]
    for t, v in med.items():
        lines.append("| %s | %.3f | %.3f | %.0f |" % (NAMES.get(t, t), v["wall_s"], v["render_s"], v["peak_mib"]))
    for t, r in ratio.items():
        lines.append("| phongview / %s | %.2f | %.2f | %.2f |" % (NAMES.get(t, t), r["wall_s"], r["render_s"],
                                                               r["peak_mib"]))
    if "vtk" in ratio:
        w, mem = ratio["vtk"]["wall_s"], ratio["vtk"]["peak_mib"]
        lines += ["", "Targets against VTK: wall time at most %.2f of its (%s: %.2f), peak memory at most %.2f of"
                  " its (%s: %.2f)." % (TARGET_WALL, "met" if w <= TARGET_WALL else "missed", w, TARGET_MEMORY,
                                       "met" if mem <= TARGET_MEMORY else "missed", mem)]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--triangles", type=int, default=1_000_000)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--json")
    ap.add_argument("--write-docs", dest="write_docs", metavar="PAGE",
                    help="rewrite this benchmark's section of PAGE (docs/performance.md) with the run")
    ap.add_argument("--child", choices=sorted(CHILDREN), help=argparse.SUPPRESS)
    ap.add_argument("--mesh", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        return run_child(args)

    import numpy as np
    try:
        subprocess.run([sys.executable, "-c", "import vtk"], check=True, capture_output=True)
    except subprocess.CalledProcessError:
        raise SystemExit("VTK's Python module is missing: apt-get install python3-vtk9")
    env = dict(os.environ)
    if os.path.isdir(BUILD_PYTHON):
        env["PYTHONPATH"] = os.path.abspath(BUILD_PYTHON) + os.pathsep + env.get("PYTHONPATH", "")
    tmp = tempfile.mkdtemp(prefix="pv_vs_vtk_")
    xvfb = None
    try:
        vertices, faces = torus(args.triangles)
        np.save(os.path.join(tmp, "vertices.npy"), vertices)
        np.save(os.path.join(tmp, "faces.npy"), faces)
        xvfb, display = start_xvfb()
        tools = ["phongview", "vtk"]
        # Open3D (python3-open3d) when it imports: its legacy visualizer, a hidden GLFW window on
        # the same X server (Debian's build has no headless renderer).
        if subprocess.run([sys.executable, "-c", "import open3d"], capture_output=True).returncode == 0:
            tools.append("open3d")
        envs = {t: dict(env, DISPLAY=display) for t in tools}
        envs["phongview"] = {k: v for k, v in env.items() if k != "DISPLAY"}
        print("%d triangles (%d vertices), %s, %d rounds, alternating; %s" % (
            len(faces), len(vertices), args.size, args.rounds, sys.executable))
        results = {t: [] for t in tools}
        for r in range(args.rounds):
            order = tools[r % len(tools):] + tools[:r % len(tools)]
            for tool in order:
                res = measure_child(tool, tmp, args.size, envs[tool])
                results[tool].append(res)
                print("  round %d %-9s wall %6.3f s  render %6.3f s  peak %7.1f MiB  covered %.3f" % (
                    r, tool, res["wall_s"], res["render_s"], res["peak_mib"], res["covered"]))
        med = {t: {k: statistics.median(x[k] for x in rs) for k in ("wall_s", "render_s", "peak_mib")}
               for t, rs in results.items()}
        print("\nmedians        wall s   render s   peak MiB")
        for t in tools:
            print("  %-9s  %8.3f  %9.3f  %9.1f" % (t, med[t]["wall_s"], med[t]["render_s"], med[t]["peak_mib"]))
        ratio = {}
        for t in tools[1:]:
            ratio[t] = {k: med["phongview"][k] / med[t][k] for k in med[t]}
            print("  phongview / %s: wall %.2f, render %.2f, peak memory %.2f" % (
                t, ratio[t]["wall_s"], ratio[t]["render_s"], ratio[t]["peak_mib"]))
        if args.write_docs:
            write_section(args.write_docs, "python_vs_vtk",
                          docs_section(len(faces), len(vertices), args.size, args.rounds, med, ratio))
            print("python_vs_vtk: wrote its section of %s" % args.write_docs, file=sys.stderr)
        if args.json:
            with open(args.json, "w") as f:
                json.dump({"triangles": int(len(faces)), "size": args.size, "runs": results, "medians": med,
                           "ratios": ratio}, f, indent=1)
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
