// Object transforms applied to meshes in double, winding kept outward.
#include "scene/scene_transform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pv {
namespace {

// cos and sin of an angle in degrees, exact at multiples of 90.
void cos_sin_deg(double deg, double& c, double& s) {
  const double r = std::fmod(deg, 360.0);
  const double q = r / 90.0;
  if (q == std::floor(q)) {
    static constexpr double kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
    const int i = (static_cast<int>(q) % 4 + 4) % 4;
    c = kCos[i];
    s = kSin[i];
    return;
  }
  const double rad = r * (std::numbers::pi / 180.0);
  c = std::cos(rad);
  s = std::sin(rad);
}

}  // namespace

glm::dmat3 transform_linear(const Transform& t) {
  double cx, sx, cy, sy, cz, sz;
  cos_sin_deg(t.rotate_deg.x, cx, sx);
  cos_sin_deg(t.rotate_deg.y, cy, sy);
  cos_sin_deg(t.rotate_deg.z, cz, sz);
  // glm is column-major: m[col][row].
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  const glm::dmat3 s(t.scale.x, 0, 0, 0, t.scale.y, 0, 0, 0, t.scale.z);
  return rz * ry * rx * s;
}

bool is_identity(const Transform& t) {
  return t.translate == glm::dvec3(0.0) && t.rotate_deg == glm::dvec3(0.0) && t.scale == glm::dvec3(1.0);
}

void apply_transform(PolygonMesh& mesh, const Transform& t) {
  if (is_identity(t)) return;
  const glm::dmat3 m = transform_linear(t);
  for (auto& p : mesh.positions) p = m * p + t.translate;
  if (t.scale.x * t.scale.y * t.scale.z < 0) {  // det(R S) = det(S): rotations keep orientation
    for (std::size_t f = 0; f < mesh.face_count(); ++f)
      std::reverse(mesh.face_indices.begin() + mesh.face_offsets[f],
                   mesh.face_indices.begin() + mesh.face_offsets[f + 1]);
  }
}

}  // namespace pv
