// Scenes and masks shared by the shadow render tests (exact and map methods):
// a floor with a plate and a box over it, and the face-interior pixels away from
// every shadow boundary by the reference's shadow rays (double).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"

namespace pv::test {

SceneObject square(const char* name, glm::dvec3 c, double h, rgb diffuse);
// The box [lo, hi], quads wound counter-clockwise seen from outside.
SceneObject box(const char* name, glm::dvec3 lo, glm::dvec3 hi);
PhongLight point_light(glm::dvec3 p);
// Floor 6 x 6 at z = 0, a plate 1.2 x 1.2 at z = 0.8, a box standing on the floor.
Scene plate_and_box();

// The hard cases both shadow methods are tested on, each built from plate_and_box.
Scene grazing_directional();    // a directional light about 87 degrees from the floor's normal
Scene light_at_89_degrees();    // floor and box, a bright point light 89 degrees from the normal
Scene light_close_to_a_face();  // a point light 0.01 above the plate
// The floor and a single polygon in the plane x = 0 (a wall), lit by a point light at light.
Scene thin_wall(glm::dvec3 light);
// Floor and plate, the floor cut into two abutting quads (one object each), under the 89-degree light.
Scene coplanar_neighbours();
// plate_and_box with a patch lying on the floor (coplanar, overlapping it).
Scene coincident_patch();

// Face-interior pixels of a w x h image whose 5 x 5 neighbourhood shows one face and
// one shadow state for every light (2 pixels from any shadow boundary); counts shadowed ones.
std::vector<std::uint8_t> away_from_shadow_edges(const Scene& s, const ReferenceImage& ref, int w, int h,
                                                 std::size_t& shadowed);

// The shadow view (ViewMode::Shadow) of one light against the reference's shadow
// rays on the pixels of mask: lit pale yellow, shadowed blue, facing away grey.
struct ShadowViewCount {
  std::size_t lit = 0, shadowed = 0, away = 0;  // by the shadow rays
  std::size_t wrong = 0;                        // pixels more than 1 level off their class's colour
  std::size_t wrongly_shadowed = 0;             // of them, lit by the rays but not shown lit (acne)
};
ShadowViewCount check_shadow_view(const Scene& s, int light, const std::vector<std::uint8_t>& rgb8,
                                  const std::vector<std::uint8_t>& mask, int w, int h);

}  // namespace pv::test
