// Flat face normals: one unit vector per polygon, oriented by its winding.
#pragma once
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/polygon_mesh.hpp"

namespace pv {

// The methods the accuracy report compares. NewellDouble is the default.
enum class NormalMethod {
  TriangleFloat,   // the seed's (B-A) x (C-A) at the first corner, float
  TriangleDouble,  // the same in double
  TriangleKahan,   // the same with Kahan's FMA difference of products (double)
  NewellFloat,     // Newell's vector area in float about the first vertex
  NewellDouble,    // Newell's vector area in double about the centroid
};

const char* normal_method_name(NormalMethod m);

struct FaceNormal {
  glm::dvec3 normal{0.0};  // unit, or exactly zero when degenerate
  bool degenerate = true;
};

// The normal of one polygon given by its points, in winding order.
FaceNormal polygon_normal(std::span<const glm::dvec3> pts,
                          NormalMethod method = NormalMethod::NewellDouble);

// One normal per face of the mesh, in face order.
std::vector<FaceNormal> face_normals(const PolygonMesh& mesh,
                                     NormalMethod method = NormalMethod::NewellDouble);

}  // namespace pv
