// Object transforms: scale, then rotate about X, Y, Z (extrinsic), then translate.
#pragma once
#include <glm/mat3x3.hpp>

#include "scene/scene.hpp"

namespace pv {

// The linear part R_z * R_y * R_x * S; multiples of 90 degrees are exact.
glm::dmat3 transform_linear(const Transform& t);

// Moves the mesh's positions to world space in double. When the determinant
// is negative (an odd number of negative scales) every face's vertex order is
// reversed, so the winding normal of a transformed face equals the
// inverse-transpose-transformed normal: outward stays outward.
void apply_transform(PolygonMesh& mesh, const Transform& t);

// True for the identity transform (nothing to do).
bool is_identity(const Transform& t);

}  // namespace pv
