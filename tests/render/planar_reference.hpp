// An independent CPU evaluation for render tests of planar, convex polygons:
// ray-plane intersection and an inside test per polygon, then the contract.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace pv::test {

struct PlanarReference {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb8;  // 3 per pixel, rows from the top
  std::vector<int> face_id;        // global face id, -1 background
};

// Every object face must be a planar convex polygon (true for the test scenes).
PlanarReference planar_reference(const Scene& scene, int width, int height);

struct PixelComparison {
  int compared = 0;     // interior pixels (3x3 neighbourhood on one face or all background)
  int face_pixels = 0;  // of which on a face
  int max_error = 0;    // in 8-bit levels, over channels
  double rmse = 0;      // levels
  int worst_x = -1, worst_y = -1;
};

// Compares actual against the reference on face interiors.
PixelComparison compare_interiors(const PlanarReference& ref, const std::vector<std::uint8_t>& actual);

// Writes NAME_actual.png, NAME_expected.png and NAME_diff.png into the test output directory.
std::string write_failure_images(const std::string& name, const PlanarReference& ref,
                                 const std::vector<std::uint8_t>& actual);

}  // namespace pv::test
