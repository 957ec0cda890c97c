#include "porosity/packing_faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace packbed::porosity {
namespace {

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100 * fraction);
  return buf;
}

}  // namespace

bool centre_in_container(const WallSet& walls, const Vec3& x) {
  return x.z() >= 0 && x.z() <= walls.height && std::hypot(x.x(), x.y()) <= walls.radius;
}

PackingFaults find_faults(const Packing& packing, const WallSet& walls, const std::vector<Overlap>& overlaps) {
  PackingFaults f;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(packing.size()); ++i) {
    const Vec3 x = packing.centres.col(i);
    const double r = packing.radii[i];
    if (!centre_in_container(walls, x)) {
      ++f.outside_container;
      continue;
    }
    double deepest = 0.0;
    for (const Wall& w : walls.walls) deepest = std::max(deepest, r - signed_distance(w, x));
    const double relative = deepest / (2 * r);
    f.max_wall_overlap_relative = std::max(f.max_wall_overlap_relative, relative);
    if (relative > f.tolerance) ++f.in_walls;
  }
  for (const Overlap& o : overlaps) {
    f.max_overlap_relative = std::max(f.max_overlap_relative, o.relative);
    if (o.relative > f.tolerance) ++f.overlapping_pairs;
  }
  return f;
}

std::vector<std::string> PackingFaults::messages(std::int64_t spheres) const {
  std::vector<std::string> m;
  const std::string of = " of " + std::to_string(spheres) + " spheres";
  if (outside_container > 0)
    m.push_back(std::to_string(outside_container) + of +
                " have their centre outside the container (below the floor, above its top or beyond the outer "
                "wall): they are in no window or cell; is the packing in metres and in this scene's container?");
  if (in_walls > 0)
    m.push_back(std::to_string(in_walls) + of + " overlap a wall by more than " + percent(tolerance) +
                " of their diameter (deepest " + percent(max_wall_overlap_relative) +
                "): the part inside wall material counts as solid");
  if (overlapping_pairs > 0)
    m.push_back(std::to_string(overlapping_pairs) + " pairs of spheres overlap by more than " + percent(tolerance) +
                " of the smaller diameter (deepest " + percent(max_overlap_relative) +
                "): the exact method counts shared volume twice (porosity_method = \"mc\" counts it once)");
  return m;
}

}  // namespace packbed::porosity
