#pragma once
// Monte Carlo void fraction as the paper measured it: uniform points in a region, each tested against
// the spheres; the standard error is sqrt(eps (1 - eps) / N) over the N points that fell in free space.
#include <cstdint>
#include <functional>

#include "core/packing.hpp"
#include "porosity/sphere_locator.hpp"

namespace packbed::porosity {

struct MonteCarloResult {
  double porosity = 0.0;
  double standard_error = 0.0;
  std::int64_t points = 0;        // drawn
  std::int64_t free_points = 0;   // inside the free cross-section
  std::int64_t solid_points = 0;  // of those, inside a sphere
};

// The horizontal free space of a region: the exact membership test, and optionally a lower bound on
// the distance from (x, y) to the boundary of that set (used to skip the exact test away from walls;
// return 0 where unknown).
struct FreeSpace {
  std::function<bool(double, double)> contains;
  std::function<double(double, double)> boundary_distance;
};

// `points` points in the cylinder of radius `bound_radius` x [z_min, z_max]; points outside the free
// space (wall material, excluded cells) are discarded. Stratified uniform sampling: the bounding box
// is cut into equal blocks of about 4 mm; the blocks meeting the circle each receive the same number
// of uniform points, discarding those outside the circle (so the
// sample is uniform and sqrt(eps(1-eps)/N) stays a conservative error), which also keeps each
// block's sphere look-ups in cache. Deterministic for `seed` whatever the thread count: block k
// draws from its own stream (seed, k) and the counts are integers.
MonteCarloResult monte_carlo_porosity(const SphereLocator& spheres, const FreeSpace& free_space,
                                      double bound_radius, double z_min, double z_max, std::int64_t points,
                                      std::uint64_t seed);

}  // namespace packbed::porosity
