// Bulk packing fraction of monodisperse drop and roll against the published sequential-deposition
// value: Visscher & Bolsterli (1972) found 0.582 for spheres that stop on three supports.
#include <catch2/catch.hpp>

#include "drop_fixtures.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;
using namespace packbed::drop_test;

namespace {

// Packs n spheres of radius r in a cylinder of D = width_d diameters and returns the solid fraction
// of the interior cylinder at least `margin` diameters from the outer wall, the floor and the
// lowest part of the top (the bed level minus margin).
double bulk_fraction(int n, double width_d, double margin, std::uint64_t seed, int points) {
  const double r = 1.5e-3, d = 2 * r;
  const Scene s = make_scene(width_d * d, 1.0, 0, 0, 0.0, d, n, seed);
  const DropResult res = drop_pack(s, std::vector<double>(static_cast<std::size_t>(n), r));
  REQUIRE(res.stats.placed == n);
  // Bed level: the height holding 90 % of the spheres, safely below the rough top.
  std::vector<double> z;
  for (Eigen::Index i = 0; i < res.packing.centres.cols(); ++i) z.push_back(res.packing.centres(2, i));
  std::sort(z.begin(), z.end());
  const double top = z[static_cast<std::size_t>(0.9 * z.size())];
  const double a = width_d * d / 2 - margin * d, z0 = margin * d, z1 = top - margin * d;
  REQUIRE(z1 > z0 + 3 * d);
  return solid_fraction(res.packing, a, z0, z1, points, seed + 100);
}

}  // namespace

TEST_CASE("drop: bulk packing fraction of monodisperse spheres, small bed", "[physics]") {
  // 12,000 spheres in a 30 d cylinder, measured 4 d from the walls: the interior holds about 4,000
  // spheres. Tolerance 0.015: sampling 2e5 points (+-0.0011), a small-window spread of a few 1e-3
  // (two seeds averaged) and the residual wall influence 4 d in.
  double sum = 0;
  for (std::uint64_t seed : {1u, 2u}) sum += bulk_fraction(12000, 30, 4, seed, 200000);
  const double phi = sum / 2;
  INFO("bulk packing fraction " << phi);
  CHECK(phi == Approx(0.582).margin(0.015));
}

TEST_CASE("drop: bulk packing fraction of monodisperse spheres, large bed", "[slow]") {
  // 150,000 spheres in a 60 d cylinder, measured 6 d from walls, floor and top: within 0.01.
  const double phi = bulk_fraction(150000, 60, 6, 3, 2000000);
  INFO("bulk packing fraction " << phi);
  CHECK(phi == Approx(0.582).margin(0.01));
}
