// The compiled half of the Python module (docs/python.md): the calls behind
// phongview.render, probe, stats, normals, reference and save_png. The pure
// Python half (phongview/__init__.py) checks and converts the arguments and
// turns what these return into arrays and dicts; the work is the command
// line's own (src/cli/api.hpp), so the results are the commands' bytes.
//
// One GL context serves the whole process: made at the first call that
// draws, kept between calls (resized when the size changes, made again only
// when another backend is asked for), and used by one call at a time: calls
// from several threads wait for each other on a mutex. The GIL is released
// while a call loads, draws or writes, so other Python threads run meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "base/quote.hpp"
#include "cli/api.hpp"
#include "cli/cli_args.hpp"
#include "cli/normals_explain.hpp"
#include "context/gl_context.hpp"
#include "io/scene_input.hpp"
#include "io/scene_json.hpp"
#include "render/png_write.hpp"
#include "scene/render_limits.hpp"
#include "scene/scene_limits.hpp"

namespace py = pybind11;

namespace {

// The exception classes phongview/__init__.py defines and hands over (_set_error_types).
py::object* g_input_error = nullptr;
py::object* g_context_error = nullptr;

// ---- Scenes.

// A mesh as the arrays phongview.mesh keeps: (N, 3) float64 positions, face
// offsets (F + 1, from 0) and the indices they delimit, both int64.
using F64Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using I64Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

struct MeshArrays {
  const double* xyz = nullptr;
  std::size_t vertices = 0;
  const std::int64_t* offsets = nullptr;  // faces + 1 of them
  std::size_t faces = 0;
  const std::int64_t* indices = nullptr;
  std::size_t corners = 0;
};

// Bad arrays: InputError in Python, "KEY: message", no file (there is none to name).
struct ArrayError : std::runtime_error {
  std::string key;
  ArrayError(const std::string& key_, const std::string& message)
      : std::runtime_error(key_ + ": " + message), key(key_) {}
};

[[noreturn]] void mesh_fail(const std::string& key, const std::string& message) {
  throw ArrayError(key, message);
}

std::string face_key(std::size_t f, std::size_t j) {
  return "faces[" + std::to_string(f) + "][" + std::to_string(j) + "]";
}

// Everything the mesh readers check of what they read (io/mesh_import_detail.hpp),
// in terms of the arrays: finite positions, faces of 3 or more corners, every
// index a vertex, the scene limits. Checked again at every call: the arrays
// are the caller's and may have changed since phongview.mesh saw them.
void check_mesh(const MeshArrays& m) {
  if (m.vertices > pv::kMaxSceneVertices)
    mesh_fail("vertices", "more than " + std::to_string(pv::kMaxSceneVertices) + " vertices (the limit)");
  if (m.faces == 0) mesh_fail("faces", "no faces");
  if (m.faces > pv::kMaxSceneFaces)
    mesh_fail("faces", "more than " + std::to_string(pv::kMaxSceneFaces) + " faces (the limit)");
  if (m.corners > pv::kMaxMeshCorners)
    mesh_fail("faces", "more than " + std::to_string(pv::kMaxMeshCorners) + " face corners (the limit)");
  for (std::size_t i = 0; i < 3 * m.vertices; ++i)
    if (!std::isfinite(m.xyz[i]))
      mesh_fail("vertices[" + std::to_string(i / 3) + "][" + std::to_string(i % 3) + "]",
                "not a finite number (" + std::string(std::isnan(m.xyz[i]) ? "nan" : "inf") + ")");
  if (m.offsets[0] != 0 || m.offsets[m.faces] != std::int64_t(m.corners))
    mesh_fail("faces", "face offsets do not cover the indices");
  for (std::size_t f = 0; f < m.faces; ++f) {
    const std::int64_t n = m.offsets[f + 1] - m.offsets[f];
    if (n < 3)
      mesh_fail("faces[" + std::to_string(f) + "]",
                "a face needs at least 3 vertices, got " + std::to_string(n));
    if (std::uint64_t(n) > pv::kMaxFaceVertices)
      mesh_fail("faces[" + std::to_string(f) + "]",
                "a face of more than " + std::to_string(pv::kMaxFaceVertices) + " vertices (the limit)");
    if (m.offsets[f + 1] > std::int64_t(m.corners))
      mesh_fail("faces", "face offsets do not cover the indices");
    for (std::int64_t k = m.offsets[f]; k < m.offsets[f + 1]; ++k) {
      const std::int64_t v = m.indices[k];
      if (v < 0 || std::uint64_t(v) >= m.vertices)
        mesh_fail(face_key(f, std::size_t(k - m.offsets[f])), "vertex index " + std::to_string(v) +
                                                                  " is out of range (" +
                                                                  std::to_string(m.vertices) + " vertices)");
    }
  }
}

pv::PolygonMesh polygon_mesh(const MeshArrays& m) {
  check_mesh(m);
  pv::PolygonMesh mesh;
  mesh.positions.resize(m.vertices);
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
  if (m.vertices) std::memcpy(mesh.positions.data(), m.xyz, m.vertices * sizeof(glm::dvec3));
  mesh.face_offsets.resize(m.faces + 1);
  for (std::size_t f = 0; f <= m.faces; ++f) mesh.face_offsets[f] = std::uint32_t(m.offsets[f]);
  mesh.face_indices.resize(m.corners);
  for (std::size_t k = 0; k < m.corners; ++k) mesh.face_indices[k] = std::uint32_t(m.indices[k]);
  return mesh;
}

// Where a call's scene comes from: phongview/__init__.py's tuple
//   ("default",) | ("file", path) | ("text", json, name, base_dir)
//   | ("mesh", vertices, offsets, indices, name)
// read while the GIL is held; the arrays stay referenced here for the call.
struct Source {
  std::string kind, file, text, name, base_dir;
  F64Array vertices;
  I64Array offsets, indices;
  MeshArrays mesh;
};

Source read_source(const py::tuple& t) {
  Source s;
  s.kind = t[0].cast<std::string>();
  if (s.kind == "file") {
    s.file = t[1].cast<std::string>();
  } else if (s.kind == "text") {
    s.text = t[1].cast<std::string>();
    s.name = t[2].cast<std::string>();
    s.base_dir = t[3].cast<std::string>();
  } else if (s.kind == "mesh") {
    s.vertices = t[1].cast<F64Array>();
    s.offsets = t[2].cast<I64Array>();
    s.indices = t[3].cast<I64Array>();
    s.name = t[4].cast<std::string>();
    if (s.vertices.ndim() != 2 || s.vertices.shape(1) != 3) mesh_fail("vertices", "expected an (N, 3) array");
    if (s.offsets.ndim() != 1 || s.offsets.shape(0) < 1 || s.indices.ndim() != 1)
      mesh_fail("faces", "expected face offsets and indices");
    s.mesh = {s.vertices.data(), std::size_t(s.vertices.shape(0)),
              s.offsets.data(),  std::size_t(s.offsets.shape(0) - 1),
              s.indices.data(),  std::size_t(s.indices.shape(0))};
  } else if (s.kind != "default") {
    throw std::invalid_argument("unknown scene source " + s.kind);
  }
  return s;
}

// The scene of a call that draws (render, probe, stats, reference): checked
// against the ranges drawing supports, as load_input_scene checks a file's.
pv::Scene drawing_scene(const Source& s, const std::vector<pv::SceneOverride>& overrides) {
  if (s.kind == "default") return pv::load_input_scene("", overrides);
  if (s.kind == "file") return pv::load_input_scene(s.file, overrides);
  pv::Scene scene = s.kind == "text" ? pv::load_scene_json(s.text, s.name, s.base_dir, overrides)
                                     : pv::mesh_memory_scene(polygon_mesh(s.mesh), s.name, overrides);
  pv::check_render_ranges(scene);
  return scene;
}

// ---- The GL context.

struct Gl {
  std::mutex mutex;
  std::unique_ptr<pv::OffscreenSession> session;
  pv::OffscreenBackend backend = pv::OffscreenBackend::Auto;
  bool forked = false;  // this process was forked from one that held a context
};
// Never destroyed by the C++ runtime at exit (the driver may be gone by then):
// _close, which phongview registers with atexit, frees the context.
Gl* g_gl = new Gl;
Gl& gl() { return *g_gl; }

// In the child of a fork (os.register_at_fork): the parent's context is not
// this process's to use or free (the driver's threads stayed in the parent),
// and the mutex may have been held by a thread that is not here. A fresh
// state, which refuses to draw if the parent had drawn: a new context on the
// driver state copied from the parent could hang.
void after_fork_in_child() {
  const bool had_context = g_gl->session != nullptr;
  (void)g_gl->session.release();
  g_gl = new Gl;  // the old one, and its mutex, left as they were
  g_gl->forked = had_context;
}

// With gl().mutex held: the session, current on this thread, at this size.
pv::OffscreenSession& session_for(pv::OffscreenBackend backend, int width, int height, double& context_ms) {
  Gl& g = gl();
  if (g.forked)
    throw pv::GlContextError(
        "this process was forked from one that had drawn with phongview, whose GL context cannot serve it: "
        "draw in a process started afresh (multiprocessing's 'spawn' or 'forkserver'), or first draw after "
        "the "
        "fork");
  const auto t0 = std::chrono::steady_clock::now();
  if (g.session && g.backend != backend) {
    g.session->context().make_current();
    g.session.reset();
  }
  if (!g.session) {
    g.session = std::make_unique<pv::OffscreenSession>(backend, width, height);
    g.backend = backend;
  }
  g.session->context().make_current();
  g.session->resize(width, height);
  context_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return *g.session;
}

// Runs fn(session) with the context current on this thread, then leaves it
// current nowhere (another thread's call makes it current there). A failure
// inside drops the context and its renderer: the next call starts afresh.
template <class Fn>
auto with_session(pv::OffscreenBackend backend, int width, int height, double& context_ms, Fn&& fn) {
  Gl& g = gl();
  std::lock_guard<std::mutex> lock(g.mutex);
  try {
    pv::OffscreenSession& s = session_for(backend, width, height, context_ms);
    auto out = fn(s);
    s.context().release_current();
    return out;
  } catch (...) {
    if (g.session) {
      try {
        g.session->context().make_current();
        g.session.reset();
      } catch (...) {
        (void)g.session.release();  // a context that cannot be made current cannot be freed either
      }
    }
    throw;
  }
}

// ---- The calls.

// The command-line words phongview/__init__.py builds (--size, --backend,
// --set, --pixel), read in the order the commands read theirs, so that of
// several faults the same one is reported.
struct Options {
  int width = 1280, height = 720;
  pv::OffscreenBackend backend = pv::OffscreenBackend::Auto;
  std::vector<pv::SceneOverride> overrides;
  int x = 0, y = 0;  // probe's --pixel
};

Options read_options(const std::vector<std::string>& words, bool probe = false) {
  const pv::CliArgs cli(words, {"--size", "--backend", "--set", "--pixel"}, {});
  Options o;
  const auto pixel = cli.value("--pixel");
  if (probe) {  // src/cli/cmd_probe.cpp
    if (!pixel) throw pv::InputError("", "--pixel", "probe needs a pixel: --pixel X,Y");
    pv::parse_int_pair(*pixel, ',', "--pixel", o.x, o.y);
  }
  cli.size(o.width, o.height);
  if (probe) pv::check_probe_pixel(*pixel, o.x, o.y, o.width, o.height);
  o.backend = pv::parse_backend(cli.value("--backend").value_or("auto"));
  o.overrides = cli.overrides();
  return o;
}

// Pixels handed to numpy without a copy: the array owns the vector.
py::array_t<std::uint8_t> image_array(std::vector<std::uint8_t>&& rgb8, int width, int height) {
  auto* owned = new std::vector<std::uint8_t>(std::move(rgb8));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  return py::array_t<std::uint8_t>({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)}, owned->data(),
                                   owner);
}

// render and stats: the image, the render --stats object's text, the depth warnings.
py::tuple render_call(const py::tuple& source_tuple, const std::vector<std::string>& words) {
  const Source source = read_source(source_tuple);
  std::vector<std::uint8_t> rgb8;
  std::string stats;
  std::vector<std::string> warnings;
  int width = 0, height = 0;
  {
    py::gil_scoped_release unlocked;
    using clock = std::chrono::steady_clock;
    const Options o = read_options(words);
    width = o.width;
    height = o.height;
    const auto t0 = clock::now();
    pv::Scene scene = drawing_scene(source, o.overrides);
    const auto t1 = clock::now();
    pv::SingleFrameAnalysis analysis = pv::start_single_frame_analysis(scene, o.width, o.height, o.backend);
    double context_ms = 0;
    pv::DriverProfile driver;
    pv::OffscreenImage img =
        with_session(o.backend, o.width, o.height, context_ms, [&](pv::OffscreenSession& s) {
          pv::prepare_single_frame(s, std::move(analysis));
          driver = s.renderer().driver();
          return pv::render_single_frame(s, std::move(scene));
        });
    const pv::CommandTimings t{std::chrono::duration<double, std::milli>(t1 - t0).count(), context_ms, 0,
                               std::chrono::duration<double, std::milli>(clock::now() - t0).count()};
    stats = pv::render_stats_json(img, driver, t).dump();
    warnings = img.stats.depth.warnings;
    rgb8 = std::move(img.rgb8);
  }
  return py::make_tuple(image_array(std::move(rgb8), width, height), stats, warnings);
}

std::string probe_call(const py::tuple& source_tuple, const std::vector<std::string>& words) {
  const Source source = read_source(source_tuple);
  py::gil_scoped_release unlocked;
  const Options o = read_options(words, true);
  const pv::Scene scene = drawing_scene(source, o.overrides);
  double context_ms = 0;
  return with_session(o.backend, o.width, o.height, context_ms, [&](pv::OffscreenSession& s) {
    return pv::probe_pixel_json(s, scene, o.x, o.y).dump();
  });
}

std::string normals_call(const py::tuple& source_tuple, bool explain,
                         const std::optional<std::string>& face) {
  const Source source = read_source(source_tuple);
  py::gil_scoped_release unlocked;
  const pv::NormalsInput in =
      source.kind == "file" ? pv::normals_input_file(source.file)
      : source.kind == "text"
          ? pv::normals_input_scene(pv::load_scene_json(source.text, source.name, source.base_dir))
      : source.kind == "mesh"
          ? pv::normals_input_scene(pv::mesh_memory_scene(polygon_mesh(source.mesh), source.name))
          : pv::normals_input_scene(pv::default_scene());
  if (face && !explain) throw pv::InputError("", "--face", "needs --explain");
  if (!explain) return pv::normals_json_text(in);
  const std::optional<std::size_t> k =
      face ? std::optional<std::size_t>(pv::parse_face_option(*face, in.mesh.face_count())) : std::nullopt;
  return pv::normals_explain_json_text(in, k);
}

py::array_t<std::uint8_t> reference_call(const py::tuple& source_tuple,
                                         const std::vector<std::string>& words) {
  const Source source = read_source(source_tuple);
  std::vector<std::uint8_t> rgb8;
  int width = 0, height = 0;
  {
    py::gil_scoped_release unlocked;
    const Options o = read_options(words);
    width = o.width;
    height = o.height;
    rgb8 = pv::scene_reference_image(drawing_scene(source, o.overrides), o.width, o.height).rgb8;
  }
  return image_array(std::move(rgb8), width, height);
}

void save_png_call(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& image,
                   const std::string& path) {
  if (image.ndim() != 3 || (image.shape(2) != 3 && image.shape(2) != 4) || image.shape(0) < 1 ||
      image.shape(1) < 1)
    throw pv::InputError("", "image", "expected an (H, W, 3) or (H, W, 4) array of uint8");
  if (image.shape(0) > 0x7fffffff || image.shape(1) > 0x7fffffff)
    throw pv::InputError("", "image", "too large for a PNG");
  pv::require_png_path(path, "path");
  const int h = int(image.shape(0)), w = int(image.shape(1)), c = int(image.shape(2));
  const std::uint8_t* pixels = image.data();
  py::gil_scoped_release unlocked;
  pv::write_png(path, w, h, c, pixels);
}

void close_call() {
  py::gil_scoped_release unlocked;
  Gl& g = gl();
  std::lock_guard<std::mutex> lock(g.mutex);
  if (!g.session) return;
  try {
    g.session->context().make_current();
    g.session.reset();
  } catch (...) {
    (void)g.session.release();
  }
}

py::object none_if(bool none, py::object value) { return none ? py::none() : value; }

}  // namespace

PYBIND11_MODULE(_phongview, m) {
  m.doc() = "phongview's compiled calls; use the phongview package, not this module";
  m.def("_set_error_types", [](py::object input_error, py::object context_error) {
    g_input_error = new py::object(std::move(input_error));  // kept for the life of the process
    g_context_error = new py::object(std::move(context_error));
  });
  m.def("_check_mesh", [](const py::tuple& source) { check_mesh(read_source(source).mesh); });
  m.def("_render", &render_call);
  m.def("_probe", &probe_call);
  m.def("_normals", &normals_call, py::arg("source"), py::arg("explain"), py::arg("face"));
  m.def("_reference", &reference_call);
  m.def("_save_png", &save_png_call);
  m.def("_close", &close_call);
  m.def("_after_fork_in_child", &after_fork_in_child);
  m.attr("version") = PV_VERSION;

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pv::InputError& e) {
      if (!g_input_error) throw;
      // The command line's line without its "phongview: error: " (src/cli/main.cpp).
      py::object err = (*g_input_error)(pv::quote_input(e.what(), 2000));
      err.attr("file") = none_if(e.file.empty(), py::str(e.file));
      err.attr("line") = none_if(e.line <= 0, py::int_(e.line));
      err.attr("column") = none_if(e.column <= 0, py::int_(e.column));
      err.attr("key") = none_if(e.key_path.empty(), py::str(e.key_path));
      PyErr_SetObject(g_input_error->ptr(), err.ptr());
    } catch (const ArrayError& e) {
      if (!g_input_error) throw;
      py::object err = (*g_input_error)(pv::quote_input(e.what(), 2000));
      err.attr("key") = py::str(e.key);
      PyErr_SetObject(g_input_error->ptr(), err.ptr());
    } catch (const pv::GlContextError& e) {
      if (!g_context_error) throw;
      PyErr_SetObject(g_context_error->ptr(), py::str(pv::quote_input(e.what(), 2000)).ptr());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "out of memory");
    }
  });
}
