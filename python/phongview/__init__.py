"""phongview from Python: render, probe, normals and the reference renderer.

    import numpy as np, phongview
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    tet = phongview.mesh(v, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    img = phongview.render(tet, size=(640, 480))        # numpy (480, 640, 3) uint8
    p = phongview.probe(tet, pixel=(300, 300))
    print(p["total"], [(l["ambient"], l["diffuse"], l["specular"]) for l in p["lights"]])

Every call does what the command of the same name does, with the same code,
and gives what that command writes: `render` the pixels of the PNG that
`phongview render` writes, `probe` the object `phongview probe` prints, and so
on (docs/python.md).

A scene is the path of a scene (.json) or mesh file (.obj .ply .stl .off), a
dict in the scene-file format, what `mesh` returns, or None for the built-in
default scene. `set` is a dict {PATH: VALUE}: what `--set PATH=VALUE` means,
with VALUE the value written as JSON (a str is a JSON string).

Bad input raises InputError (a ValueError) with the command line's message;
no GL context raises ContextError (a RuntimeError).

Threads: one GL context serves the process, made at the first call that
draws and kept. Calls that draw (render, stats, probe) from several threads
are served one at a time, in turn: each waits for the one before, none fails
for it. The GIL is released while a call loads, draws or writes, so other
Python threads run meanwhile; normals and reference draw nothing and run
side by side. A process forked after its parent has drawn cannot draw
(ContextError): use multiprocessing's "spawn" or "forkserver" start method.
"""

import atexit as _atexit
import json as _json
import numbers as _numbers
import os as _os
import struct as _struct
import warnings as _warnings
import zlib as _zlib

import numpy as _np

from . import _phongview

__all__ = [
    "render", "probe", "stats", "normals", "reference", "mesh", "save_png",
    "Image", "Mesh", "InputError", "ContextError", "PhongviewWarning",
]
__version__ = _phongview.version


class InputError(ValueError):
    """Bad input: a scene, mesh, array or argument phongview refuses.

    The message is the command line's error line without its
    "phongview: error: " prefix. `file`, `line` and `column` say where (None
    where unknown or for arguments of the call); `key` is the scene key or
    option at fault (e.g. "objects[1].material.shininess", "--size",
    "faces[3][1]"), None when there is none.
    """

    def __init__(self, message, file=None, line=None, column=None, key=None):
        super().__init__(message)
        self.file, self.line, self.column, self.key = file, line, column, key


class ContextError(RuntimeError):
    """No GL context could be made (neither EGL nor OSMesa); the message says what was tried."""


class PhongviewWarning(UserWarning):
    """What `phongview render` prints as "phongview: warning: ..." (the depth buffer's warnings)."""


_phongview._set_error_types(InputError, ContextError)
_atexit.register(_phongview._close)
_os.register_at_fork(after_in_child=_phongview._after_fork_in_child)


def _png_bytes(pixels):
    """An 8-bit RGB or RGBA image as PNG bytes (no filter, zlib level 6)."""
    h, w, c = pixels.shape
    rows = _np.zeros((h, w * c + 1), _np.uint8)  # each row after its filter byte, 0: none
    rows[:, 1:] = pixels.reshape(h, w * c)

    def chunk(kind, data):
        return _struct.pack(">I", len(data)) + kind + data + _struct.pack(">I", _zlib.crc32(kind + data))

    header = _struct.pack(">IIBBBBB", w, h, 8, 2 if c == 3 else 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", _zlib.compress(rows.tobytes(), 6))
            + chunk(b"IEND", b""))


class Image(_np.ndarray):
    """An image: a numpy array (H, W, 3) of uint8, row 0 at the top.

    A Jupyter cell whose value is an Image shows the picture (_repr_png_).
    """

    def _repr_png_(self):
        a = _np.asarray(self)
        if a.ndim != 3 or a.shape[2] not in (3, 4) or a.dtype != _np.uint8 or 0 in a.shape:
            return None  # a slice that is no longer an image: shown as an array
        return _png_bytes(_np.ascontiguousarray(a))

    def save(self, path):
        """Writes the image as a PNG file at path (save_png)."""
        save_png(self, path)


class Mesh:
    """A mesh given as arrays (see `mesh`): one object named `name`."""

    __slots__ = ("vertices", "face_offsets", "face_indices", "name")

    def __init__(self, vertices, face_offsets, face_indices, name):
        self.vertices = vertices          # (N, 3) float64, the caller's own array where it was one
        self.face_offsets = face_offsets  # (F + 1,) int64: face f is face_indices[off[f]:off[f + 1]]
        self.face_indices = face_indices  # int64
        self.name = name

    @property
    def face_count(self):
        return len(self.face_offsets) - 1

    def __repr__(self):
        return "phongview.Mesh(%d vertices, %d faces, name=%r)" % (len(self.vertices), self.face_count, self.name)


def _fail(key, message):
    raise InputError("%s: %s" % (key, message), key=key)


def mesh(vertices, faces, name="mesh"):
    """A scene of one mesh given as arrays, with a mesh file's defaults.

    vertices: an (N, 3) array of floats (float64 is used as it is, without a
    copy; other number types are converted). faces: an (F, k) array of
    integers with k >= 3, or a list of index lists (polygons of any size
    from 3), each index into vertices. The scene is what reading the same mesh
    from a file gives: one object named `name`, the default material, a light
    placed for it and a camera framing it.

    Raises InputError, before anything is drawn, for a wrong dtype or shape
    (e.g. (N, 2)), a NaN or infinite coordinate, a face of fewer than 3
    vertices, or an index out of range. Nothing is written to disk.
    """
    if not isinstance(name, str):
        raise TypeError("name must be a str")
    v = _np.asarray(vertices)
    if v.dtype.kind not in "fiu":
        _fail("vertices", "expected an (N, 3) array of numbers, got dtype %s" % v.dtype)
    if v.ndim != 2 or v.shape[1] != 3:
        _fail("vertices", "expected an (N, 3) array, got shape %s" % (v.shape,))
    v = _np.ascontiguousarray(v, dtype=_np.float64)

    f = faces
    if not isinstance(f, _np.ndarray):
        try:  # a list of lists of one size reads as an (F, k) array
            f = _np.asarray(faces)
        except (TypeError, ValueError):  # faces of different sizes
            f = None
    if f is not None and f.dtype != object and f.ndim == 2:
        if f.dtype.kind not in "iu":
            _fail("faces", "expected integer vertex indices, got dtype %s" % f.dtype)
        if f.ndim != 2 or f.shape[1] < 3:
            _fail("faces", "expected an (F, k) array with k >= 3, got shape %s" % (f.shape,))
        offsets = _np.arange(0, f.size + 1, max(f.shape[1], 1), dtype=_np.int64)[: f.shape[0] + 1]
        flat = f.reshape(-1)
    else:
        try:
            lists = [list(face) for face in faces]
        except TypeError:
            _fail("faces", "expected an (F, k) array of integers or a list of index lists")
        offsets = _np.zeros(len(lists) + 1, _np.int64)
        _np.cumsum([len(face) for face in lists], out=offsets[1:])
        flat = _np.asarray([i for face in lists for i in face])
        if flat.size == 0:
            flat = flat.astype(_np.int64)
        for i, face in enumerate(lists):
            for j, index in enumerate(face):
                if not isinstance(index, _numbers.Integral) or isinstance(index, bool):
                    _fail("faces[%d][%d]" % (i, j), "expected an integer vertex index, got %r" % (index,))
                if not 0 <= index < len(v):
                    _fail("faces[%d][%d]" % (i, j), "vertex index %d is out of range (%d vertices)" % (index, len(v)))
    too_big = _np.uint64(_np.iinfo(_np.int64).max)  # as uint64: a Python int would compare in float64
    if flat.dtype.kind == "u" and flat.size and flat.max() > too_big:
        big = int(_np.argmax(flat > too_big))
        face = int(_np.searchsorted(offsets, big, side="right")) - 1
        _fail("faces[%d][%d]" % (face, big - offsets[face]),
              "vertex index %d is out of range (%d vertices)" % (flat[big], len(v)))
    indices = _np.ascontiguousarray(flat, dtype=_np.int64)
    m = Mesh(v, offsets, indices, name)
    _phongview._check_mesh(_source(m))  # the checks every call repeats, so they fail here first
    return m


def _json_default(value):
    if isinstance(value, (_np.ndarray, _np.generic)):
        return value.tolist()
    raise TypeError("%r cannot be written as JSON" % (value,))


def _source(scene):
    if scene is None:
        return ("default",)
    if isinstance(scene, Mesh):
        return ("mesh", scene.vertices, scene.face_offsets, scene.face_indices, scene.name)
    if isinstance(scene, dict):
        # Written out with one key a line, so that an error's line and column point into this text.
        text = _json.dumps(scene, indent=2, default=_json_default)
        return ("text", text, "<dict>", "")
    try:
        path = _os.fspath(scene)
    except TypeError:
        raise TypeError("scene must be a path, a dict, a phongview.mesh or None, not %s"
                        % type(scene).__name__) from None
    if isinstance(path, bytes):
        path = _os.fsdecode(path)
    return ("file", path)


def _int_pair(value, what, sep):
    try:
        a, b = value
    except (TypeError, ValueError):
        raise TypeError("%s must be a pair of integers" % what) from None
    for n in (a, b):
        if not isinstance(n, _numbers.Integral) or isinstance(n, bool):
            raise TypeError("%s must be a pair of integers, got %r" % (what, value))
    return "%d%s%d" % (a, sep, b)


def _words(size, backend="auto", set=None, pixel=None):
    """The command-line words of the call: --size, --backend, --set, --pixel."""
    words = ["--size", _int_pair(size, "size", "x")]
    if not isinstance(backend, str):
        raise TypeError("backend must be 'auto', 'osmesa' or 'egl'")
    words += ["--backend", backend]
    if set is not None:
        items = set.items() if isinstance(set, dict) else set
        for path, value in items:
            if not isinstance(path, str):
                raise TypeError("set's keys must be str (scene paths), got %r" % (path,))
            words += ["--set", "%s=%s" % (path, _json.dumps(value, default=_json_default))]
    if pixel is not None:
        words += ["--pixel", _int_pair(pixel, "pixel", ",")]
    return words


def _image(pixels):
    return pixels.view(Image)


def render(scene=None, size=(640, 480), backend="auto", set=None):
    """The image `phongview render` draws: an Image (H, W, 3) uint8, row 0 at the top.

    size is (width, height). backend: "auto" (EGL, then OSMesa), "osmesa"
    or "egl". The depth buffer's warnings, which the command prints, are
    emitted as PhongviewWarning.
    """
    pixels, _, warns = _phongview._render(_source(scene), _words(size, backend, set))
    for w in warns:
        _warnings.warn(w, PhongviewWarning, stacklevel=2)
    return _image(pixels)


def stats(scene=None, size=(640, 480), backend="auto", set=None):
    """The object `phongview render --stats` prints, as a dict (the frame is drawn to get it).

    Its timings_ms are this call's: "context" is the time to get the
    process's context (made on first use, then only made current), "encode"
    is 0 (no PNG is written). programs_compiled counts over the life of the
    process's context, which every call shares.
    """
    _, text, _ = _phongview._render(_source(scene), _words(size, backend, set))
    return _json.loads(text)


def probe(scene, pixel, size=(640, 480), backend="auto", set=None):
    """The object `phongview probe --pixel X,Y` prints, as a dict.

    pixel is (x, y), x from the left and y from the top of the image of the
    given size: the surface point under it, N, L, V, R, each light's terms,
    the expected 8-bit pixel and the one the GPU drew.
    """
    return _json.loads(_phongview._probe(_source(scene), _words(size, backend, set, pixel)))


def normals(scene, explain=False, face=None):
    """The object `phongview normals --json` prints, as a dict; with explain,
    the one `normals --explain [--face K] --json` prints (face: K)."""
    if face is not None:
        if isinstance(face, bool) or not isinstance(face, (_numbers.Integral, str)):
            raise TypeError("face must be an integer")
        face = face if isinstance(face, str) else "%d" % face
    return _json.loads(_phongview._normals(_source(scene), bool(explain), face))


def reference(scene=None, size=(640, 480), set=None):
    """The double-precision reference image of the scene (the CPU contract,
    one ray per pixel centre; the lit view with the scene's terms): an Image
    (H, W, 3) uint8, row 0 at the top."""
    return _image(_phongview._reference(_source(scene), _words(size, "auto", set)))


def save_png(image, path):
    """Writes an (H, W, 3) or (H, W, 4) uint8 array as a PNG file at path.

    Atomic as the command line's images are: the PNG goes to a temporary file
    beside path, renamed over it only when every byte is written; on any
    failure the old file is untouched and InputError says why.
    """
    a = _np.asarray(image)
    if a.dtype != _np.uint8:
        _fail("image", "expected an (H, W, 3) or (H, W, 4) array of uint8, got dtype %s" % a.dtype)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] == 0 or a.shape[1] == 0:
        _fail("image", "expected an (H, W, 3) or (H, W, 4) array of uint8, got shape %s" % (a.shape,))
    path = _os.fspath(path)
    if isinstance(path, bytes):
        path = _os.fsdecode(path)
    _phongview._save_png(_np.ascontiguousarray(a), path)
