#include "porosity/monte_carlo.hpp"

#include <cmath>

#include "core/rng.hpp"

namespace packbed::porosity {
namespace {

// splitmix64: decorrelates the per-chunk seeds of neighbouring chunk numbers.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr std::int64_t chunk_size = 1 << 16;

}  // namespace

MonteCarloResult monte_carlo_porosity(const SphereLocator& spheres, const std::function<bool(double, double)>& in_free_space,
                                      double bound_radius, double z_min, double z_max, std::int64_t points,
                                      std::uint64_t seed) {
  MonteCarloResult res;
  res.points = points;
  const std::int64_t chunks = (points + chunk_size - 1) / chunk_size;
  std::int64_t free_points = 0, solid_points = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : free_points, solid_points)
  for (std::int64_t k = 0; k < chunks; ++k) {
    Rng rng(mix(seed ^ mix(static_cast<std::uint64_t>(k))));
    const std::int64_t n = std::min(chunk_size, points - k * chunk_size);
    for (std::int64_t i = 0; i < n; ++i) {
      // Rejection from the bounding square keeps this to two uniforms and no trig.
      double x, y;
      do {
        x = rng.uniform(-bound_radius, bound_radius);
        y = rng.uniform(-bound_radius, bound_radius);
      } while (x * x + y * y > bound_radius * bound_radius);
      const double z = rng.uniform(z_min, z_max);
      if (!in_free_space(x, y)) continue;
      ++free_points;
      if (spheres.inside_any(x, y, z)) ++solid_points;
    }
  }
  res.free_points = free_points;
  res.solid_points = solid_points;
  if (free_points > 0) {
    res.porosity = 1.0 - static_cast<double>(solid_points) / static_cast<double>(free_points);
    res.standard_error = std::sqrt(res.porosity * (1 - res.porosity) / static_cast<double>(free_points));
  }
  return res;
}

}  // namespace packbed::porosity
