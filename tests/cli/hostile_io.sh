#!/usr/bin/env bash
# Hostile files, special files and failed writes against the real binary: each
# case exits 2 with exactly one line on stderr that names the file at fault
# (never an empty stderr, a hang, a crash or a raw control byte), within a
# stated peak memory where a limit guards an allocation. $1 = phongview, $2 = repo root.
set -euo pipefail
exec python3 - "$@" <<'PYEOF'
import json, os, resource, shutil, signal, subprocess, sys, tempfile, time

exe, root = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="pv_hostile_")
P = lambda name: os.path.join(tmp, name)
TRI = "[[0,0,0],[1,0,0],[0,1,0]]"
def write(name, data):
    with open(P(name), "wb") as f: f.write(data if isinstance(data, bytes) else data.encode())
    return P(name)

failures, count = [], [0]

def run(args, limit_fsize=None, timeout=20, as_nobody=False, binary=None):
    """Runs phongview (binary: another copy of it); returns (exit status or None after a hang, stdout,
    stderr, 0)."""
    def pre():
        if as_nobody:
            os.setgroups([]); os.setgid(65534); os.setuid(65534)
        if limit_fsize is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes past the limit fail with EFBIG
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_fsize, limit_fsize))
    env = dict(os.environ, PHONGVIEW_NO_HUGEPAGES="1")
    if as_nobody and "suppressions=" in env.get("LSAN_OPTIONS", ""):
        # The sanitizer build's leak suppressions, copied where nobody can read them.
        opts = env["LSAN_OPTIONS"].split(":")
        for i, o in enumerate(opts):
            if o.startswith("suppressions="):
                copy = P("lsan.supp")
                shutil.copy(o.split("=", 1)[1], copy)
                os.chmod(copy, 0o644)
                opts[i] = "suppressions=" + copy
        env["LSAN_OPTIONS"] = ":".join(opts)
    p = subprocess.Popen([binary or exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=pre,
                         env=env)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill(); p.communicate()
        return None, b"", b"", 0
    return p.returncode, out, err, 0

def run_measured(args, timeout=20):
    """As run(), with the child's own peak RSS in MiB (wait4)."""
    env = dict(os.environ, PHONGVIEW_NO_HUGEPAGES="1")
    p = subprocess.Popen([exe] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    t0 = time.time()
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid: break
        if time.time() - t0 > timeout:
            p.kill(); os.wait4(p.pid, 0)
            return None, b"", b"", 0
        time.sleep(0.01)
    err = p.stderr.read()
    code = os.waitstatus_to_exitcode(status)
    return code, b"", err, ru.ru_maxrss / 1024.0

def check(name, args, names_file, expect, rss_mib=None, **kw):
    count[0] += 1
    code, out, err, rss = (run_measured(args) if rss_mib else run(args, **kw))
    text = err.decode("utf-8", "replace")
    lines = err.split(b"\n")
    why = []
    if code is None: why.append("did not finish within 20 s (a hang)")
    elif code != 2: why.append("exit status %s, expected 2" % code)
    if not (len(lines) == 2 and lines[1] == b"" and lines[0]):
        why.append("%d lines on stderr, expected exactly 1" % (len(lines) - 1))
    first = lines[0].decode("utf-8", "replace")
    if not first.startswith("phongview: error: " + names_file + ":"):
        why.append("does not name %r" % names_file)
    if expect not in first: why.append("lacks %r" % expect)
    if any(b < 0x20 or b == 0x7f for b in lines[0]): why.append("raw control byte on stderr")
    if rss_mib and rss > rss_mib + overhead[0]:
        why.append("peak RSS %.1f MiB, limit %d + %.1f" % (rss, rss_mib, overhead[0]))
    if why: failures.append("%s: %s\n    got: %r" % (name, "; ".join(why), text[:300]))

out_png = P("out.png")
# What the binary itself takes beyond the 10 MiB allowed for a release build's
# own footprint (a sanitizer's shadow memory, say): measured on a refusal that
# allocates nothing, and added to the limits, so the release build is held to
# the limits as stated.
overhead = [max(0.0, run_measured(["render", P("missing.obj"), "-o", out_png])[3] - 10.0)]

# Special files as inputs: a FIFO (no writer: opening must not block), devices, a directory.
os.mkfifo(P("pipe.json")); os.mkfifo(P("pipe.obj"))
check("FIFO scene", ["render", P("pipe.json"), "-o", out_png], P("pipe.json"), "is a FIFO")
check("FIFO mesh", ["render", P("pipe.obj"), "-o", out_png], P("pipe.obj"), "is a FIFO")
scene_fifo = write("fifo_ref.json", '{"objects": [{"mesh": "pipe.obj"}]}')
check("FIFO mesh in a scene", ["render", scene_fifo, "-o", out_png], scene_fifo, "objects[0].mesh: ")
for dev, link in (("/dev/zero", "zero.json"), ("/dev/urandom", "random.obj"), ("/dev/zero", "zero.ply")):
    os.symlink(dev, P(link))
    check(dev + " as " + link, ["render", P(link), "-o", out_png], P(link), "is a device")
os.mkdir(P("d.obj"))
check("directory d.obj", ["render", P("d.obj"), "-o", out_png], P("d.obj"), "is a directory")
check("directory d.obj (normals)", ["normals", P("d.obj")], P("d.obj"), "is a directory")
scene_dir = write("dir_ref.json", '{"objects": [{"mesh": "d.obj"}]}')
check("directory mesh in a scene", ["render", scene_dir, "-o", out_png], scene_dir, "objects[0].mesh: ")

# NUL bytes: in the scene text, and in a mesh path inside a scene (names the scene, not the mesh).
nul_scene = write("nul.json", b'{"background": 0.5}\x00')
check("NUL in a scene", ["render", nul_scene, "-o", out_png], nul_scene + ":1:20", "NUL byte")
nul_path = write("nul_path.json", '{"objects": [{"mesh": "a\\u0000b.obj"}]}')
check("NUL in a mesh path", ["render", nul_path, "-o", out_png], nul_path, "objects[0].mesh: ")

# Escapes: a newline, ESC and BEL in a file name, and in a file's contents.
evil = P("a\nb\x1b]0;owned\x07.obj")
check("control bytes in a file name", ["render", evil, "-o", out_png], P("a\\x0ab\\x1b]0;owned\\x07.obj"),
      "file not found")
evil_ply = write("evil.ply", b"ply\nformat ascii 1.0\n\x1b]0;owned\x07 x\nend_header\n")
check("control bytes in a file", ["render", evil_ply, "-o", out_png], evil_ply, "\\x1b]0;owned\\x07")
evil_obj = write("evil.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\n\x1b]0;owned\x07 1 2\nf 1 2 3\n")
count[0] += 1
code, _, err, _ = run(["render", evil_obj, "-o", out_png, "--size", "16x16"])
if code != 0 or b"\x1b" in err or b"\x07" in err or b"\\x1b]0;owned\\x07" not in err:
    failures.append("OBJ keyword with escapes: exit %s, stderr %r" % (code, err[:300]))

# Counts checked before the allocation they size: peak RSS stays small.
ply = write("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nelement face 21000000\nproperty list uchar int vertex_indices\n"
            "end_header\n")
with open(P("huge.ply"), "r+b") as f: f.truncate(21000000 * 13 + 200)  # sparse: the size of 21M faces
check("21M-face PLY", ["render", ply, "-o", out_png], ply, "more than 20000000 faces", rss_mib=20)
face = write("bigface.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf " + "1 2 3 " * 70000 + "\n")
check("OBJ face of 210k corners", ["render", face, "-o", out_png], face + ":4", "more than 65536 vertices", rss_mib=20)
objs = write("objects.json", b'{"objects": [' + b"{}," * 22000000 + b"{}]}")
# The 66 MB file itself is read (that is the limit's size); the 22M objects never are built.
check("22M empty objects", ["render", objs, "-o", out_png], objs, "more than 4096 objects", rss_mib=200)
os.unlink(objs)
zeros = write("values.json", b'{"objects": [{"polygons": [[' + b"0," * 5000000 + b"0]]}]}")
check("5M numbers", ["render", zeros, "-o", out_png], zeros, "more than 4000000 values", rss_mib=500)
os.unlink(zeros)

# Numbers the GPU's float cannot take.
huge = write("huge_colour.json", '{"objects": [{"polygons": [%s]}], "lights": [{"diffuse": 1e38}]}' % TRI)
check("colour 1e38", ["render", huge, "-o", out_png], huge, "lights[0].diffuse[0]: must be <= 1e6")
far = write("far.json", '{"objects": [{"polygons": [[[0,0,0],[1e20,0,0],[0,1,0]]]}]}')
check("coordinate 1e20", ["render", far, "-o", out_png], far, "objects[0]: vertex 1 (1e+20, 0, 0) is outside the coordinate range")
# A mesh inside the range near its edge: the light phongview places for it stays inside too.
edge = write("edge.obj", "v 9e14 9e14 9e14\nv 9.5e14 9e14 9e14\nv 9e14 9.5e14 9e14\nf 1 2 3\n")
count[0] += 1
code, _, err, _ = run(["render", edge, "-o", out_png, "--size", "16x16"])
if code != 0: failures.append("mesh near the range's edge: exit %s, %r" % (code, err[:300]))
shiny = write("shiny.json", '{"objects": [{"polygons": [%s], "material": {"shininess": 1e300}}]}' % TRI)
check("shininess 1e300", ["probe", shiny, "--pixel", "1,1"], shiny, "must be <= 1e6")

# Command-line numbers: whole numbers in their documented ranges, refused before any work.
for v in ("inf", "1e300", "2.5", "0", "-1", "", "1000001", "99999999999999999999"):
    check("--frames %r" % v, ["--frames", v], "<command line>", "--frames: expects an integer in [1, 1000000]")
for v in ("0x10", "16x", "1e3x16", "16384x16385", "-1x5"):
    check("--size %r" % v, ["render", "-o", out_png, "--size", v], "<command line>", "--size")
check("--pixel 1.5,2", ["probe", "--pixel", "1.5,2", "--size", "8x8"], "<command line>", "--pixel")

# Outputs: /dev/full fails (not "rendered"), a failed write keeps the old file, no temporary left.
check("/dev/full", ["render", "-o", "/dev/full", "--size", "32x32"], "/dev/full", "No space left on device")
check("output in a missing folder", ["render", "-o", P("nope/out.png"), "--size", "8x8"], P("nope/out.png"),
      "No such file or directory")
os.mkdir(P("d.png"))  # a .png name: another extension is refused before the output is looked at
check("output is a directory", ["render", "-o", P("d.png"), "--size", "8x8"], P("d.png"), "is a directory")
check("output of another format", ["render", "-o", P("out.jpg"), "--size", "8x8"], "<command line>",
      "-o: '%s': phongview writes PNG images only" % P("out.jpg"))
old = write("old.png", b"the old file" * 100)
before = sorted(os.listdir(tmp))
check("write past RLIMIT_FSIZE", ["render", "-o", old, "--size", "256x256"], old, "File too large",
      limit_fsize=1200)
count[0] += 1
with open(old, "rb") as f:
    if f.read() != b"the old file" * 100: failures.append("failed write: the old file was changed")
if sorted(os.listdir(tmp)) != before: failures.append("failed write left files: %s" % (set(os.listdir(tmp)) - set(before)))
# A read-only old file is kept and named (root may write any file: the case runs as nobody then).
# nobody may not reach the build tree (a checkout in a private folder): it runs a copy in tmp.
nobody = os.geteuid() == 0
binary = None
if nobody:
    os.chmod(tmp, 0o777)
    binary = P("phongview-copy")
    shutil.copy(exe, binary)
    os.chmod(binary, 0o755)
ro = write("ro.png", b"read-only" * 100)
if nobody:
    os.chown(ro, 65534, 65534)
os.chmod(ro, 0o444)
check("read-only output", ["render", "-o", ro, "--size", "8x8"], ro, "cannot write: Permission denied",
      as_nobody=nobody, binary=binary)
if binary:
    os.unlink(binary)
    if os.path.exists(P("lsan.supp")):
        os.unlink(P("lsan.supp"))
count[0] += 1
with open(ro, "rb") as f:
    if f.read() != b"read-only" * 100: failures.append("read-only output: the old file was replaced")
count[0] += 1
code, _, err, _ = run(["render", "-o", "/dev/null", "--size", "16x16"])
if code != 0: failures.append("/dev/null as output: exit %s, %r" % (code, err[:200]))

shutil.rmtree(tmp, ignore_errors=True)
if failures:
    print("%d of %d hostile cases failed:" % (len(failures), count[0]))
    for f in failures: print("  " + f)
    sys.exit(1)
print("all %d hostile cases: exit 2, one line naming the file, no hang, memory bounded" % count[0])
PYEOF
