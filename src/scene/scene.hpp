// The scene model: camera, lights, objects with materials, render settings.
#pragma once
#include <string>
#include <vector>

#include "geometry/polygon_mesh.hpp"
#include "scene/material.hpp"
#include "scene/camera.hpp"

namespace pv {

// Lights a scene may have: the shader's light array has this compile-time size.
inline constexpr std::size_t kMaxLights = 8;

struct Transform {
  glm::dvec3 translate{0.0};
  glm::dvec3 rotate_deg{0.0};  // applied X, then Y, then Z (extrinsic), after scale
  glm::dvec3 scale{1.0};       // a negative product flips the winding
};

struct SceneObject {
  std::string name;
  PolygonMesh mesh;  // world space (transform applied), double
  PhongMaterial material;
  std::string mesh_path;  // as written in the scene ("" for inline polygons)
  std::string mesh_file;  // mesh_path resolved against the scene's directory
  Transform transform;
};

enum class ShadingFrequency { Fragment, Vertex, Face };  // Phong, Gouraud, flat

// What the image shows: the lit image, a false-colour view of one light's
// cos(N,L), cos(V,R) (Blinn: cos(N,H)) or cos^a, the lit image with I > 1 marked,
// or lit / shadowed / facing away for one light (docs/contract.md, Light casters and shadows).
enum class ViewMode { Lit = 0, CosNL = 1, CosVR = 2, SpecularFactor = 3, Saturation = 4, Shadow = 5 };

// render.shadow_method (docs/contract.md, Light casters and shadows): stencil shadow
// volumes (exact), shadow maps (fast, within the map tolerance) or by the scene's size.
enum class ShadowMethod { Exact = 0, Map = 1, Auto = 2 };

struct RenderSettings {
  bool two_sided = false;
  bool show_normals = false;
  double normals_length = 0.1;       // fraction of the scene's bounding radius
  bool normals_at_vertices = false;  // the face's normal also at each of its vertices (the overlay's option)
  bool show_edges = false;           // polygon edges overlay
  bool edges_diagonals = false;      // with it, the triangulation's diagonals
  ShadingFrequency shading = ShadingFrequency::Fragment;
  int msaa_samples = 0;  // 0 or 1: none
  SpecularModel specular_model = SpecularModel::Phong;
  bool shadows = false;                             // render.shadows: vis in the lighting sum
  ShadowMethod shadow_method = ShadowMethod::Auto;  // render.shadow_method
  int shadow_map_size = 2048;     // render.shadow_map.size: texels a side, 2^k in [256, 8192]
  int shadow_map_pcf = 1;         // render.shadow_map.pcf: the filter's width in texels, 1 (none), 3 or 5
  ViewMode view = ViewMode::Lit;  // render.view
  int view_light = 0;             // render.view_light: the light a false-colour view shows
  bool term_ambient = true, term_diffuse = true,
       term_specular = true;  // render.terms: the I_a, I_d, I_s switches
};

struct Scene {
  Camera camera;
  bool has_camera = false;  // false: framed automatically (docs/contract.md, Camera and pixels)
  rgb background{0.1};
  rgb ambient{0.0};  // g_a: scene-wide ambient (version 2)
  std::vector<PhongLight> lights;
  std::vector<SceneObject> objects;
  RenderSettings render;
  std::string file;  // where it came from ("" for built-in)
};

// The seed's chain of three polygons ABCD, CDEF, EFHG, folded so each face
// has its own normal (also assets/scenes/chain.json).
Scene default_scene();

// The bounding box of every object.
Bounds scene_bounds(const Scene& scene);

// The camera the scene uses: its own, or one framing its bounds (given: the
// scene's bounds when the caller already has them).
Camera effective_camera(const Scene& scene);
Camera effective_camera(const Scene& scene, const Bounds& bounds);

// What the lighting equation reads from the scene besides lights and materials.
SceneLighting scene_lighting(const Scene& scene);

// "exact", "map", "auto": as scene files spell them.
const char* shadow_method_name(ShadowMethod m);

// "point", "directional", "spot": as scene files spell them.
const char* light_type_name(LightType type);

// Total faces over all objects.
std::size_t scene_face_count(const Scene& scene);

}  // namespace pv
