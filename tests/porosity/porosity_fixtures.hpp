#pragma once
// Scenes (the equidistant rule by hand, then resolved: tests/resolved_by_hand.hpp) and quick random
// packings for the porosity tests.
#include <cmath>
#include <vector>

#include "core/packing.hpp"
#include "core/rng.hpp"
#include "core/scene.hpp"
#include "core/scene_resolve.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/wall_set.hpp"
#include "tests/resolved_by_hand.hpp"

namespace porosity_fixtures {

inline packbed::Scene scene_with(double D, int tubes, double tube_t, int plates, double plate_t,
                                 double plate_inner = 0.0, double H = 0.1) {
  packbed::Scene s;
  s.container.diameter = D;
  s.container.height = H;
  s.inserts.count = tubes;
  s.inserts.thickness = tube_t;
  s.inserts.height = H;
  s.inserts.radii = packbed::equidistant_radii(D, tubes);
  s.plates.count = plates;
  s.plates.thickness = plate_t;
  s.plates.inner_radius = plate_inner;
  s.plates.height = H;
  for (int k = 0; k < plates; ++k) s.plates.angles.push_back(2 * M_PI * k / plates);
  s.sizes.classes = {{2e-3, 1.0}};
  s.amount.count = 1000;  // resolve's check that the bed fits the container needs an amount
  return packbed::test::resolve_checked(s);
}

// Random sequential addition of equal spheres into the scene's container below z_top, keeping clear
// of every wall: a quick non-overlapping random packing (packing fraction ~0.3 at saturation).
inline packbed::Packing rsa_packing(const packbed::Scene& scene, double r, double z_top, int target,
                                    std::uint64_t seed, int max_attempts = 2000000) {
  const packbed::WallSet walls = packbed::build_walls(scene);
  packbed::Rng rng(seed);
  const double R = walls.radius;
  packbed::CellGrid grid(packbed::Vec3(-R, -R, 0), packbed::Vec3(R, R, z_top), 2 * r);
  std::vector<packbed::Vec3> xs;
  for (int attempt = 0; attempt < max_attempts && static_cast<int>(xs.size()) < target; ++attempt) {
    double x, y;
    rng.in_disk(R - r, x, y);
    const packbed::Vec3 p(x, y, rng.uniform(r, z_top - r));
    bool ok = packbed::admits(walls, p, r);
    if (ok)
      grid.for_each_candidate(p, 2 * r, [&](std::int32_t j) {
        if ((xs[j] - p).squaredNorm() < 4 * r * r) ok = false;
      });
    if (!ok) continue;
    grid.insert(static_cast<std::int32_t>(xs.size()), p);
    xs.push_back(p);
  }
  packbed::Packing pk;
  pk.centres.resize(3, static_cast<Eigen::Index>(xs.size()));
  pk.radii = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(xs.size()), r);
  for (std::size_t i = 0; i < xs.size(); ++i) pk.centres.col(static_cast<Eigen::Index>(i)) = xs[i];
  return pk;
}

// Equal spheres of radius r at the given centres.
inline packbed::Packing packing_of(const std::vector<packbed::Vec3>& xs, double r) {
  packbed::Packing p;
  p.centres.resize(3, static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) p.centres.col(static_cast<Eigen::Index>(i)) = xs[i];
  p.radii = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(xs.size()), r);
  return p;
}

}  // namespace porosity_fixtures
