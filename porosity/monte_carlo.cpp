#include "porosity/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"

namespace packbed::porosity {
namespace {

// splitmix64: decorrelates the per-block seeds of neighbouring block numbers.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Raster of the horizontal free space: 1 = whole pixel free, 0 = whole pixel outside, 2 = test.
struct Raster {
  double lo, inv, pixel;
  int n;
  std::vector<unsigned char> state;
  int at(double x, double y) const {
    const int i = static_cast<int>((x - lo) * inv), j = static_cast<int>((y - lo) * inv);
    if (i < 0 || j < 0 || i >= n || j >= n) return 2;
    return state[static_cast<std::size_t>(j) * n + i];
  }
};

Raster build_raster(const FreeSpace& fs, double R) {
  Raster r;
  r.n = 512;
  r.lo = -R;
  r.pixel = 2 * R / r.n;
  r.inv = 1 / r.pixel;
  r.state.assign(static_cast<std::size_t>(r.n) * r.n, 2);
  if (!fs.boundary_distance) return r;
  const double half_diagonal = r.pixel * std::sqrt(0.5) * (1 + 1e-9) + 1e-12 * R;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < r.n; ++j)
    for (int i = 0; i < r.n; ++i) {
      const double x = r.lo + (i + 0.5) * r.pixel, y = r.lo + (j + 0.5) * r.pixel;
      if (fs.boundary_distance(x, y) > half_diagonal)
        r.state[static_cast<std::size_t>(j) * r.n + i] = fs.contains(x, y) ? 1 : 0;
    }
  return r;
}

}  // namespace

MonteCarloResult monte_carlo_porosity(const SphereLocator& spheres, const FreeSpace& free_space,
                                      double bound_radius, double z_min, double z_max, std::int64_t points,
                                      std::uint64_t seed) {
  MonteCarloResult res;
  res.points = points;
  const Raster raster = build_raster(free_space, bound_radius);
  const double block = 4e-3;
  const int nx = std::max(1, static_cast<int>(std::ceil(2 * bound_radius / block)));
  const int nz = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / block)));
  const double bx = 2 * bound_radius / nx, bz = (z_max - z_min) / nz;
  const double R2 = bound_radius * bound_radius;
  // Blocks that meet the circle share the points; each keeps only those inside it.
  std::vector<std::int64_t> active;
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(nx) * nx; ++k) {
    const int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
    const double x0 = -bound_radius + i * bx, y0 = -bound_radius + j * bx;
    const double nxd = std::max(0.0, std::max(x0, -(x0 + bx))), nyd = std::max(0.0, std::max(y0, -(y0 + bx)));
    if (nxd * nxd + nyd * nyd < R2)
      for (int l = 0; l < nz; ++l) active.push_back(k + static_cast<std::int64_t>(nx) * nx * l);
  }
  const std::int64_t blocks = static_cast<std::int64_t>(active.size());
  const std::int64_t base = points / blocks, extra = points % blocks;
  std::int64_t free_points = 0, solid_points = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : free_points, solid_points)
  for (std::int64_t a = 0; a < blocks; ++a) {
    const std::int64_t k = active[static_cast<std::size_t>(a)];
    const int i = static_cast<int>(k % nx), j = static_cast<int>((k / nx) % nx), l = static_cast<int>(k / (static_cast<std::int64_t>(nx) * nx));
    const double x0 = -bound_radius + i * bx, y0 = -bound_radius + j * bx, z0 = z_min + l * bz;
    const double fx = std::max(std::fabs(x0), std::fabs(x0 + bx)), fy = std::max(std::fabs(y0), std::fabs(y0 + bx));
    const bool inside_circle = fx * fx + fy * fy <= R2;
    Rng rng(mix(seed ^ mix(static_cast<std::uint64_t>(k))));
    const std::int64_t n = base + (a < extra ? 1 : 0);
    for (std::int64_t q = 0; q < n; ++q) {
      const double x = x0 + bx * rng.uniform(), y = y0 + bx * rng.uniform(), z = z0 + bz * rng.uniform();
      if (!inside_circle && x * x + y * y > R2) continue;
      const int st = raster.at(x, y);
      if (st == 0 || (st == 2 && !free_space.contains(x, y))) continue;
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
