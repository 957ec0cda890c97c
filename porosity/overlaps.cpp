#include "porosity/overlaps.hpp"

#include <algorithm>

#include "geometry/cell_grid.hpp"
#include "porosity/region.hpp"

namespace packbed::porosity {

std::vector<Overlap> find_overlaps(const Packing& p, const std::vector<std::int32_t>& ids, double max_radius,
                                   const Vec3& box_lo, const Vec3& box_hi) {
  std::vector<Overlap> out;
  if (ids.empty()) return out;
  // A grid over the container, not over the centres' bounding box: one stray sphere far away would
  // blow the grid up.
  CellGrid grid(box_lo, box_hi, 2 * max_radius);
  for (std::int32_t i : ids) grid.insert(i, p.centres.col(i));
  for (std::int32_t i : ids) {
    const Vec3 xi = p.centres.col(i);
    grid.for_each_candidate(xi, 2 * max_radius, [&](std::int32_t j) {
      if (j <= i) return;
      const Vec3 d = p.centres.col(j) - xi;
      const double dist = d.norm(), ri = p.radii[i], rj = p.radii[j];
      if (dist >= ri + rj) return;
      const double depth = ri + rj - dist;
      const Vec3 point = dist > 0 ? Vec3(xi + d * ((ri - depth / 2) / dist)) : xi;
      out.push_back({i, j, point, overlap_volume(ri, rj, dist), depth, depth / (2 * std::min(ri, rj))});
    });
  }
  return out;
}

}  // namespace packbed::porosity
