#include "porosity/wall_distance_profile.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace packbed::porosity {

std::vector<WallDistanceBin> wall_distance_profile(const SphereLocator& spheres, const FreeSpace& free_space,
                                                   const std::function<double(double, double)>& wall_distance,
                                                   double bound_radius, double z_min, double z_max, double bin,
                                                   double max_distance, std::int64_t points, std::uint64_t seed) {
  const int nb = std::max(1, static_cast<int>(std::ceil(max_distance / bin)));
  std::vector<std::int64_t> total(static_cast<std::size_t>(nb), 0), solid(static_cast<std::size_t>(nb), 0);
  // Fixed chunks, one stream each: reproducible for any thread count.
  const std::int64_t chunk = 1 << 15, chunks = (points + chunk - 1) / chunk;
  const double R2 = bound_radius * bound_radius;
#pragma omp parallel
  {
    std::vector<std::int64_t> t(static_cast<std::size_t>(nb), 0), s(static_cast<std::size_t>(nb), 0);
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t k = 0; k < chunks; ++k) {
      Rng rng(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(k) * 0xbf58476d1ce4e5b9ULL + 1);
      const std::int64_t n = std::min(chunk, points - k * chunk);
      for (std::int64_t q = 0; q < n; ++q) {
        const double x = rng.uniform(-bound_radius, bound_radius), y = rng.uniform(-bound_radius, bound_radius);
        const double z = rng.uniform(z_min, z_max);
        if (x * x + y * y > R2 || !free_space.contains(x, y)) continue;
        const int b = static_cast<int>(wall_distance(x, y) / bin);
        if (b < 0 || b >= nb) continue;
        ++t[static_cast<std::size_t>(b)];
        if (spheres.inside_any(x, y, z)) ++s[static_cast<std::size_t>(b)];
      }
    }
#pragma omp critical
    for (int b = 0; b < nb; ++b) {
      total[static_cast<std::size_t>(b)] += t[static_cast<std::size_t>(b)];
      solid[static_cast<std::size_t>(b)] += s[static_cast<std::size_t>(b)];
    }
  }
  std::vector<WallDistanceBin> out;
  for (int b = 0; b < nb; ++b) {
    const std::int64_t n = total[static_cast<std::size_t>(b)];
    if (n == 0) continue;
    WallDistanceBin w;
    w.distance = (b + 0.5) * bin;
    w.points = n;
    w.porosity = 1.0 - static_cast<double>(solid[static_cast<std::size_t>(b)]) / static_cast<double>(n);
    w.standard_error = std::sqrt(w.porosity * (1 - w.porosity) / static_cast<double>(n));
    out.push_back(w);
  }
  return out;
}

}  // namespace packbed::porosity
