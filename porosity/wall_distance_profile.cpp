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
  // Stratified as in monte_carlo_porosity: ~4 mm blocks meeting the circle share the points, block k
  // draws from its own stream, so the result is reproducible for any thread count and each block's
  // sphere look-ups stay in cache.
  const double block = 4e-3;
  const int nx = std::max(1, static_cast<int>(std::ceil(2 * bound_radius / block)));
  const int nz = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / block)));
  const double bx = 2 * bound_radius / nx, bz = (z_max - z_min) / nz;
  const double R2 = bound_radius * bound_radius;
  std::vector<std::int64_t> active;
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(nx) * nx; ++k) {
    const double x0 = -bound_radius + static_cast<int>(k % nx) * bx, y0 = -bound_radius + static_cast<int>(k / nx) * bx;
    const double ex = std::max(0.0, std::max(x0, -(x0 + bx))), ey = std::max(0.0, std::max(y0, -(y0 + bx)));
    if (ex * ex + ey * ey < R2)
      for (int l = 0; l < nz; ++l) active.push_back(k + static_cast<std::int64_t>(nx) * nx * l);
  }
  const std::int64_t blocks = static_cast<std::int64_t>(active.size());
  const std::int64_t base = points / blocks, extra = points % blocks;
#pragma omp parallel
  {
    std::vector<std::int64_t> t(static_cast<std::size_t>(nb), 0), s(static_cast<std::size_t>(nb), 0);
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t a = 0; a < blocks; ++a) {
      const std::int64_t k = active[static_cast<std::size_t>(a)];
      const double x0 = -bound_radius + static_cast<int>(k % nx) * bx, y0 = -bound_radius + static_cast<int>((k / nx) % nx) * bx;
      const double z0 = z_min + static_cast<int>(k / (static_cast<std::int64_t>(nx) * nx)) * bz;
      Rng rng(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(k) * 0xbf58476d1ce4e5b9ULL + 1);
      const std::int64_t n = base + (a < extra ? 1 : 0);
      for (std::int64_t q = 0; q < n; ++q) {
        const double x = x0 + bx * rng.uniform(), y = y0 + bx * rng.uniform(), z = z0 + bz * rng.uniform();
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
