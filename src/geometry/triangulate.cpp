// Polygon triangulation (first version: a fan).
#include "geometry/triangulate.hpp"

namespace pv {

std::size_t triangulate_polygon(std::span<const glm::dvec3> pts, const glm::dvec3&,
                                std::vector<std::uint32_t>& out) {
  if (pts.size() < 3) return 0;
  for (std::uint32_t i = 1; i + 1 < pts.size(); ++i) {
    out.push_back(0);
    out.push_back(i);
    out.push_back(i + 1);
  }
  return pts.size() - 2;
}

}  // namespace pv
