#pragma once
// All walls of a resolved scene: floor, outer wall, tubes, plates. The one place both packers and the
// porosity layer ask "is a sphere here allowed?" and "which walls does it touch?".
#include <vector>

#include "core/scene.hpp"
#include "core/scene_resolve.hpp"  // outer_face_radius
#include "core/vec.hpp"
#include "geometry/wall.hpp"

namespace packbed {

struct WallSet {
  double radius = 0.0;  // radius of the outer wall's inside face [m], see outer_face_radius
  double height = 0.0;  // container height [m]; the top is open
  std::vector<Wall> walls;  // floor first, then outer wall, tubes inside out, plates by angle
};

WallSet build_walls(const Scene& scene);


// A sphere of radius r at x is admissible when it lies inside the container (above the floor, inside
// the outer wall) and overlaps no wall by more than `tolerance` (absolute, metres).
bool admits(const WallSet& walls, const Vec3& x, double r, double tolerance = 0.0);

}  // namespace packbed
