#include "packers/pour/insertion.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "geometry/cell_grid.hpp"
#include "packers/pour/rain_slab.hpp"

namespace packbed::pour {

InsertionSlab insertion_slab(const Scene& scene, const std::vector<double>& radii) {
  const DemParameters& prm = scene.dem;
  InsertionSlab slab{prm.insertion_z_min, prm.insertion_z_max};
  if (prm.insertion_z_max > 0) {
    check_insertion_slab(scene);
    return slab;
  }
  if (prm.pouring == DemParameters::Pouring::rain)
    throw InputError("dem.insertion_z_max", "a rain pour needs its insertion slab (resolve() places it above the expected bed)");
  double solid_volume = 0.0, r_max = 0.0;
  for (double r : radii) {
    solid_volume += (4.0 / 3.0) * M_PI * r * r * r;
    r_max = std::max(r_max, r);
  }
  const double radius = scene.container.diameter / 2;
  const double area = M_PI * radius * radius;
  slab.z_max = slab.z_min + std::max(4 * r_max, solid_volume / (kCloudPackingFraction * area));
  return slab;
}

double rain_batch_time(const DemParameters& prm, const InsertionSlab& slab) {
  const double slab_height = slab.z_max - slab.z_min;
  const double v0 = prm.initial_velocity;
  return prm.gravity > 0 ? (std::sqrt(v0 * v0 + 2 * prm.gravity * slab_height) - v0) / prm.gravity
                         : slab_height / std::max(v0, 1e-3);
}

std::size_t rain_count_due(const DemParameters& prm, std::int64_t batch, std::int64_t batch_steps, double dt,
                           std::size_t pool) {
  const double target = prm.insertion_rate * double(batch + 1) * double(batch_steps) * dt;
  return std::min(pool, static_cast<std::size_t>(std::ceil(target)));
}

std::vector<Vec3> place_spheres(const WallSet& walls, const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius,
                                int n, const std::vector<double>& radii, std::size_t first, std::size_t count,
                                const InsertionSlab& slab, Rng& rng, int attempts) {
  std::vector<Vec3> placed;
  if (first >= radii.size() || count == 0) return placed;
  const std::size_t last = std::min(radii.size(), first + count);
  double r_max = *std::max_element(radii.begin() + first, radii.begin() + last);
  for (int i = 0; i < n; ++i) r_max = std::max(r_max, radius[i]);

  // Only spheres that can reach the slab matter; they go into a grid of cell 2 r_max.
  const double lo_z = slab.z_min - 2 * r_max, hi_z = slab.z_max + 2 * r_max;
  CellGrid grid(Vec3(-walls.radius, -walls.radius, lo_z), Vec3(walls.radius, walls.radius, hi_z), 2 * r_max);
  std::vector<Vec3> centres;
  std::vector<double> radii_in_grid;
  auto remember = [&](const Vec3& c, double r) {
    grid.insert(static_cast<std::int32_t>(centres.size()), c);
    centres.push_back(c);
    radii_in_grid.push_back(r);
  };
  for (int i = 0; i < n; ++i)
    if (x(2, i) > lo_z && x(2, i) < hi_z) remember(x.col(i), radius[i]);

  for (std::size_t k = first; k < last; ++k) {
    const double r = radii[k];
    const double disk = walls.radius - r;
    const double z_lo = slab.z_min + r, z_hi = slab.z_max - r;
    if (disk <= 0 || z_hi < z_lo) break;
    bool ok = false;
    Vec3 c;
    for (int a = 0; a < attempts && !ok; ++a) {
      double px, py;
      rng.in_disk(disk, px, py);
      c = Vec3(px, py, rng.uniform(z_lo, z_hi));
      if (!admits(walls, c, r)) continue;
      ok = true;
      grid.for_each_candidate(c, r + r_max, [&](std::int32_t id) {
        if (!ok) return;
        const double reach = r + radii_in_grid[id];
        if ((centres[id] - c).squaredNorm() < reach * reach) ok = false;
      });
    }
    if (!ok) break;
    remember(c, r);
    placed.push_back(c);
  }
  return placed;
}

}  // namespace packbed::pour
