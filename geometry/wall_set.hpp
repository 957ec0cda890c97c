#pragma once
// All walls of a resolved scene: floor, outer wall, tubes, plates. The one place both packers and the
// porosity layer ask "is a sphere here allowed?" and "which walls does it touch?".
#include <vector>

#include "core/scene.hpp"
#include "core/vec.hpp"
#include "geometry/wall.hpp"

namespace packbed {

struct WallSet {
  double radius = 0.0;  // radius of the outer wall's inside face [m], see outer_face_radius
  double height = 0.0;  // container height [m]; the top is open
  std::vector<Wall> walls;  // floor first, then outer wall, tubes inside out, plates by angle
};

WallSet build_walls(const Scene& scene);

// Radius of the outer wall's inside face (docs/design.md, "Container and walls"): with thick inserts
// (n > 0, thickness t) the outer wall is as thick as the tubes and centred on D/2, so its face is at
// D/2 - t/2 and every gap, the outermost included, is D/(2n+1) - t. Without inserts (or with
// volume-less ones) it is D/2.
double outer_face_radius(const Scene& scene);

// A sphere of radius r at x is admissible when it lies inside the container (above the floor, inside
// the outer wall) and overlaps no wall by more than `tolerance` (absolute, metres).
bool admits(const WallSet& walls, const Vec3& x, double r, double tolerance = 0.0);

}  // namespace packbed
