"""phongview.mesh: a mesh from numpy arrays is the same scene as the same
mesh read from an OBJ file, and bad arrays are refused before anything is drawn."""
import json

import numpy as np
import pytest

import phongview
from conftest import cli, cli_image


def uv_sphere(rows=24, cols=40, quads=False):
    """A closed sphere: the poles' triangle fans, quads (or two triangles each) between."""
    v = [[0.0, 0.0, 1.0]]
    for i in range(1, rows):
        t = np.pi * i / rows
        for j in range(cols):
            p = 2 * np.pi * j / cols
            v.append([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p) * 0.8, np.cos(t)])
    v.append([0.0, 0.0, -1.0])
    ring = lambda i, j: 1 + (i - 1) * cols + j % cols  # noqa: E731
    faces = [[0, ring(1, j), ring(1, j + 1)] for j in range(cols)]
    for i in range(1, rows - 1):
        for j in range(cols):
            a, b, c, d = ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)
            faces += [[a, b, c, d]] if quads else [[a, b, c], [a, c, d]]
    south = len(v) - 1
    faces += [[south, ring(rows - 1, j + 1), ring(rows - 1, j)] for j in range(cols)]
    return np.array(v), faces


def write_obj(path, vertices, faces):
    with open(path, "w") as f:
        for x, y, z in vertices:
            f.write("v %r %r %r\n" % (float(x), float(y), float(z)))
        for face in faces:
            f.write("f %s\n" % " ".join(str(int(i) + 1) for i in face))


@pytest.mark.parametrize("quads", [False, True])
def test_a_numpy_mesh_renders_as_the_same_obj(tmp_path, quads):
    v, faces = uv_sphere(quads=quads)
    obj = tmp_path / "mesh.obj"
    write_obj(obj, v, faces)
    m = phongview.mesh(v, faces if quads else np.array(faces, np.int32))
    for size in [(200, 150), (97, 131)]:
        img = phongview.render(m, size=size)
        np.testing.assert_array_equal(img, cli_image(tmp_path, obj, size))
        np.testing.assert_array_equal(img, phongview.render(str(obj), size=size))
    p = phongview.probe(m, pixel=(100, 75), size=(200, 150))
    assert p == json.loads(cli("probe", obj, "--pixel", "100,75", "--size", "200x150").stdout)
    assert p["object_name"] == "mesh"  # the OBJ's stem, as phongview names a mesh file's object
    n, want = phongview.normals(m), json.loads(cli("normals", obj, "--json").stdout)
    # The sphere is closed (its rings wrap round, its poles fan), its faces listed to point out.
    assert n["objects"] == [{"name": "mesh", "first_face": 0, "faces": len(faces), "closed": True,
                             "orientation": "outward", "boundary_edges": 0, "non_manifold_edges": 0}]
    n.pop("objects"), want.pop("objects")  # a file's object is named by its path
    assert n == want


def test_a_numpy_mesh_takes_set_as_the_obj_does(tmp_path):
    v, faces = uv_sphere()
    obj = tmp_path / "mesh.obj"
    write_obj(obj, v, faces)
    sets = {"objects[0].material.diffuse": [0.2, 0.9, 0.3], "objects[0].transform": {"scale": [1, -1, 1],
            "rotate_deg": [20, 0, 0]}, "camera.eye": [0, -4, 1], "render.msaa": 4}
    m = phongview.mesh(v, faces)
    np.testing.assert_array_equal(phongview.render(m, size=(160, 120), set=sets),
                                  cli_image(tmp_path, obj, (160, 120), sets))


def test_float64_vertices_are_not_copied():
    v, faces = uv_sphere()
    m = phongview.mesh(v, np.array(faces))
    assert m.vertices is v or np.shares_memory(m.vertices, v)
    assert phongview.mesh(v.astype(np.float32), faces).vertices.dtype == np.float64


def test_mixed_face_sizes_and_numpy_index_types(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 1.6, 0.2]])
    faces = [[0, 1, 2, 3], np.array([3, 2, 4], np.uint16)]
    obj = tmp_path / "mesh.obj"
    write_obj(obj, v, faces)
    np.testing.assert_array_equal(phongview.render(phongview.mesh(v, faces), size=(90, 70)),
                                  cli_image(tmp_path, obj, (90, 70)))


TET = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
TET_FACES = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]

BAD = [
    ("vertices (N, 2)", TET[:, :2], TET_FACES, "vertices: expected an (N, 3) array, got shape (4, 2)"),
    ("vertices 1-D", TET.reshape(-1), TET_FACES, "vertices: expected an (N, 3) array, got shape (12,)"),
    ("vertices of strings", np.array([["a", "b", "c"]]), [[0, 0, 0]], "vertices: expected an (N, 3) array of numbers"),
    ("vertices complex", TET.astype(complex), TET_FACES, "vertices: expected an (N, 3) array of numbers"),
    ("NaN", np.where(np.arange(12).reshape(4, 3) == 7, np.nan, TET), TET_FACES,
     "vertices[2][1]: not a finite number (nan)"),
    ("infinity", np.where(np.arange(12).reshape(4, 3) == 0, np.inf, TET), TET_FACES,
     "vertices[0][0]: not a finite number (inf)"),
    ("index out of range", TET, [[0, 2, 1], [0, 1, 4]], "faces[1][2]: vertex index 4 is out of range (4 vertices)"),
    ("negative index", TET, np.array([[0, 2, 1], [0, -1, 3]]), "faces[1][1]: vertex index -1 is out of range (4 vertices)"),
    ("index list out of range", TET, [[0, 2, 1, 9]], "faces[0][3]: vertex index 9 is out of range (4 vertices)"),
    ("huge unsigned index", TET, np.array([[0, 1, 2], [0, 1, 2**63 + 5]], np.uint64),
     "faces[1][2]: vertex index 9223372036854775813 is out of range (4 vertices)"),
    ("faces (F, 2)", TET, np.array([[0, 1], [1, 2]]), "faces: expected an (F, k) array with k >= 3, got shape (2, 2)"),
    ("faces of floats", TET, np.array(TET_FACES, float), "faces: expected integer vertex indices, got dtype float64"),
    ("face of two", TET, [[0, 1, 2], [1, 2]], "faces[1]: a face needs at least 3 vertices, got 2"),
    ("float index", TET, [[0, 1, 2.5], [1, 2, 3, 0]], "faces[0][2]: expected an integer vertex index, got 2.5"),
    ("no faces", TET, [], "faces: no faces"),
    ("no faces array", TET, np.zeros((0, 3), int), "faces: no faces"),
    ("faces not a list", TET, 7, "faces: expected an (F, k) array of integers or a list of index lists"),
]


@pytest.mark.parametrize("name,vertices,faces,message", BAD, ids=[b[0] for b in BAD])
def test_bad_arrays_are_refused_by_mesh(name, vertices, faces, message):
    with pytest.raises(phongview.InputError) as e:
        phongview.mesh(vertices, faces)
    assert str(e.value).startswith(message), str(e.value)
    assert isinstance(e.value, ValueError)
    assert e.value.file is None and e.value.line is None and e.value.column is None
    assert e.value.key == message.split(":")[0]


def test_arrays_changed_after_mesh_are_checked_again():
    v = TET.copy()
    m = phongview.mesh(v, TET_FACES)
    v[3, 2] = np.nan  # mesh kept the array itself
    with pytest.raises(phongview.InputError, match=r"vertices\[3\]\[2\]: not a finite number \(nan\)"):
        phongview.render(m, size=(32, 32))
    with pytest.raises(phongview.InputError, match="not a finite number"):
        phongview.normals(m)
    v[3, 2] = 1
    assert phongview.render(m, size=(32, 32)).shape == (32, 32, 3)


def test_coordinates_beyond_what_drawing_supports_are_the_cli_error(tmp_path):
    v = TET * 1e16
    obj = tmp_path / "mesh.obj"
    write_obj(obj, v, TET_FACES)
    from conftest import cli_error
    want = cli_error("render", obj, "-o", tmp_path / "x.png")
    with pytest.raises(phongview.InputError) as e:
        phongview.render(phongview.mesh(v, TET_FACES))
    # The same words after the file name, which an array does not have.
    assert str(e.value).split(": ", 1)[1] == want.split(": ", 1)[1]
