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

// `points` uniform points in the cylinder of radius `bound_radius` x [z_min, z_max]; points where
// `in_free_space(x, y)` is false (wall material, excluded cells) are discarded. Deterministic for `seed` whatever the
// thread count: points come in fixed chunks, chunk k from its own stream (seed, k), and the counts
// are integers summed in any order.
MonteCarloResult monte_carlo_porosity(const SphereLocator& spheres, const std::function<bool(double, double)>& in_free_space,
                                      double bound_radius, double z_min, double z_max, std::int64_t points,
                                      std::uint64_t seed);

}  // namespace packbed::porosity
