#include "porosity/overlaps.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/cell_grid.hpp"
#include "porosity/region.hpp"

namespace packbed::porosity {

std::vector<Overlap> find_overlaps(const Packing& p, const std::vector<std::int32_t>& ids, double max_radius) {
  std::vector<Overlap> out;
  if (ids.empty()) return out;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::int32_t i : ids) {
    lo = lo.cwiseMin(p.centres.col(i));
    hi = hi.cwiseMax(p.centres.col(i));
  }
  CellGrid grid(lo, hi + Vec3::Constant(1e-12), 2 * max_radius);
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
