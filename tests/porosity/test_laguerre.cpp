// Laguerre tessellation against lattices whose cells are known: FCC rhombic dodecahedra (packing
// fraction pi/(3 sqrt 2)), simple cubic cubes (pi/6), including cells clipped by the domain faces.
#include <catch2/catch.hpp>

#include <cmath>

#include "porosity/laguerre.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;
using namespace packbed::porosity;
using porosity_fixtures::packing_of;

TEST_CASE("Laguerre cells of FCC and simple cubic lattices", "[physics]") {
  // FCC, d = 1, cube edge sqrt 2, 4 x 4 x 4 cells; the domain is the lattice's box.
  const double a = std::sqrt(2.0);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> xs;
  const int n = 4;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& b : basis) xs.emplace_back((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a);
  const Packing f = packing_of(xs, 0.5);
  const double L = n * a;
  auto region = [&](const Vec3& x) { return ((x.array() >= -0.25 * a).all() && (x.array() <= L - 0.25 * a).all()) ? 0 : -1; };
  auto dist = [&](const Vec3& x) {
    return std::min((x.array() + 0.25 * a).minCoeff(), (L - 0.25 * a - x.array()).minCoeff());
  };
  std::vector<std::int32_t> all, interior;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(f.size()); ++i) {
    all.push_back(i);
    if ((f.centres.col(i).array() > 1.0).all() && (f.centres.col(i).array() < L - 1.5).all()) interior.push_back(i);
  }
  REQUIRE(interior.size() > 10);
  const LaguerreResult lf = laguerre_analysis(f, all, interior, 1.0, L - 1.5, region, dist, 1000, 1);
  for (std::size_t k = 0; k < interior.size(); ++k) {
    CHECK(lf.clipped[k] == 0);
    CHECK(lf.cell_volume[k] == Approx(a * a * a / 4).epsilon(1e-9));
    CHECK(lf.local_packing_fraction[k] == Approx(M_PI / (3 * std::sqrt(2.0))).epsilon(1e-9));
  }
  // FCC pores: octahedral (diameter (sqrt 2 - 1) d) and tetrahedral ((sqrt(3/2) - 1) d).
  REQUIRE(!lf.pore_diameters.empty());
  for (double p : lf.pore_diameters) {
    const bool octa = std::fabs(p - (std::sqrt(2.0) - 1)) < 1e-6, tetra = std::fabs(p - (std::sqrt(1.5) - 1)) < 1e-6;
    CHECK((octa || tetra));
  }

  // Simple cubic, d = 1, centres at (i + 1/2): every cell is the unit cube, also those the box clips.
  xs.clear();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) xs.emplace_back(i + 0.5, j + 0.5, k + 0.5);
  const Packing s = packing_of(xs, 0.5);
  auto region_s = [&](const Vec3& x) { return ((x.array() >= 0).all() && (x.array() <= 5).all()) ? 0 : -1; };
  auto dist_s = [&](const Vec3& x) { return std::min(x.minCoeff(), (5 - x.array()).minCoeff()); };
  std::vector<std::int32_t> ids;
  for (std::int32_t i = 0; i < 125; ++i) ids.push_back(i);
  const LaguerreResult ls = laguerre_analysis(s, ids, ids, 0, 5, region_s, dist_s, 20000, 3);
  int clipped = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (ls.clipped[k]) {
      ++clipped;
      CHECK(ls.cell_volume[k] == Approx(1.0).margin(0.07));  // ~4 sigma of the clipped cells' Monte Carlo
    } else {
      CHECK(ls.cell_volume[k] == Approx(1.0).epsilon(1e-9));
    }
  }
  CHECK(clipped >= 98);  // the 5^3 - 3^3 surface cells at least
}
