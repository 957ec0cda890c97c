#include "geometry/wall_set.hpp"

namespace packbed {

WallSet build_walls(const Scene& scene) {
  WallSet set;
  set.radius = outer_face_radius(scene);
  set.height = scene.container.height;
  set.walls.push_back(Floor{});
  set.walls.push_back(OuterWall{set.radius});
  const double half_t = scene.inserts.thickness / 2;
  for (double r : scene.inserts.radii)
    set.walls.push_back(Tube{r - half_t, r + half_t, scene.inserts.height});
  for (double angle : scene.plates.angles)
    set.walls.push_back(Plate{angle, scene.plates.inner_radius, set.radius,
                              scene.plates.thickness / 2, scene.plates.height});
  return set;
}

bool admits(const WallSet& walls, const Vec3& x, double r, double tolerance) {
  for (const Wall& w : walls.walls)
    if (signed_distance(w, x) < r - tolerance) return false;
  return true;
}

}  // namespace packbed
