// Structure measures against crystal values: Steinhardt q4/q6 of FCC and HCP shells, FCC g(r) peaks,
// g(r) -> 1 for a random packing, coordination of a lattice.
#include <catch2/catch.hpp>

#include <cmath>

#include "porosity/structure.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;
using namespace packbed::porosity;
using porosity_fixtures::packing_of;

namespace {

std::vector<std::int32_t> all_ids(const Packing& p) {
  std::vector<std::int32_t> ids;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(p.size()); ++i) ids.push_back(i);
  return ids;
}

// FCC lattice (cube edge sqrt(2) d) of n^3 cells, spheres of diameter d = 1.
std::vector<Vec3> fcc(int n) {
  const double a = std::sqrt(2.0);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> xs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& b : basis) xs.emplace_back((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a);
  return xs;
}

// A sphere and its 12 HCP neighbours at distance 1: hexagon in the plane, triangles above and below
// in the same (eclipsed) orientation.
std::vector<Vec3> hcp_shell() {
  std::vector<Vec3> xs = {Vec3::Zero()};
  for (int k = 0; k < 6; ++k) xs.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0);
  const double h = std::sqrt(2.0 / 3.0), rho = 1 / std::sqrt(3.0);
  for (int s : {-1, 1})
    for (int k = 0; k < 3; ++k)
      xs.emplace_back(rho * std::cos(M_PI / 6 + k * 2 * M_PI / 3), rho * std::sin(M_PI / 6 + k * 2 * M_PI / 3), s * h);
  return xs;
}

}  // namespace

TEST_CASE("Steinhardt q4 and q6 of FCC and HCP neighbour shells", "[physics]") {
  const Packing f = packing_of(fcc(4), 0.5);
  // An interior particle: lattice point (2a, 2a, 2a) is index ((2*4+2)*4+2)*4 = 168.
  const std::int32_t centre = ((2 * 4 + 2) * 4 + 2) * 4;
  REQUIRE((f.centres.col(centre) - Vec3::Constant(2 * std::sqrt(2.0))).norm() < 1e-12);
  const BondOrder bf = bond_order(f, {centre}, all_ids(f));
  CHECK(bf.neighbours[0] == 12);
  CHECK(bf.q6[0] == Approx(0.57452).margin(1e-4));
  CHECK(bf.q4[0] == Approx(0.19094).margin(1e-4));
  CHECK(bf.crystal_like[0] == 1);

  const Packing h = packing_of(hcp_shell(), 0.5);
  const BondOrder bh = bond_order(h, {0}, all_ids(h));
  CHECK(bh.neighbours[0] == 12);
  CHECK(bh.q6[0] == Approx(0.48476).margin(1e-4));
  CHECK(bh.q4[0] == Approx(0.09722).margin(1e-4));
}

TEST_CASE("coordination number of FCC is 12 in the interior", "[unit]") {
  const Packing f = packing_of(fcc(4), 0.5);
  const std::int32_t centre = ((2 * 4 + 2) * 4 + 2) * 4;
  CHECK(coordination_numbers(f, {centre}, all_ids(f), 1e-6)[0] == 12);
  CHECK(coordination_numbers(f, {0}, all_ids(f), 1e-6)[0] == 3);  // a cube corner
}

TEST_CASE("g(r) of FCC peaks at d, sqrt(2) d, sqrt(3) d and 2 d", "[physics]") {
  const int n = 6;
  const Packing f = packing_of(fcc(n), 0.5);
  const double L = n * std::sqrt(2.0);
  // References in the middle; the domain is the lattice box; density 4 / a^3.
  std::vector<std::int32_t> refs;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(f.size()); ++i)
    if ((f.centres.col(i) - Vec3::Constant(L / 2)).cwiseAbs().maxCoeff() < 1.0) refs.push_back(i);
  const double density = 4 / std::pow(std::sqrt(2.0), 3);
  auto inside = [&](const Vec3& x) { return (x.array() >= -0.3).all() && (x.array() <= L - 0.4).all(); };
  const double bin = 0.02;
  const auto g = radial_distribution(f, refs, all_ids(f), density, 2.2, bin, inside);
  REQUIRE(g.size() == 110);
  auto g_at = [&](double r) { return g[static_cast<std::size_t>(r / bin)].g; };
  for (double peak : {1.0, std::sqrt(2.0), std::sqrt(3.0), 2.0}) {
    INFO("peak at " << peak);
    // The peak's shell count lands in the bin at r or just below it (rounding of the distance).
    CHECK(std::max(g_at(peak - bin / 2), g_at(peak + bin / 2)) > 3.0);
    CHECK(g_at(peak + 0.1) == 0.0);
  }
  CHECK(g_at(0.9) == 0.0);
}

TEST_CASE("g(r) of a random packing tends to 1 at large r", "[physics]") {
  const Scene s = porosity_fixtures::scene_with(0.06, 0, 0, 0, 0);
  const double r = 1.5e-3, H = 0.06;
  const Packing p = porosity_fixtures::rsa_packing(s, r, H, 3000, 7, 200000);
  REQUIRE(p.size() > 1500);
  const double R = s.container.diameter / 2;
  auto inside = [&](const Vec3& x) { return x.z() >= r && x.z() <= H - r && std::hypot(x.x(), x.y()) <= R - r; };
  const double volume = M_PI * (R - r) * (R - r) * (H - 2 * r);
  std::vector<std::int32_t> refs;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(p.size()); ++i) refs.push_back(i);
  const auto g = radial_distribution(p, refs, refs, p.size() / volume, 6 * 2 * r, 0.25 * r, inside);
  double tail = 0.0;
  int n = 0;
  for (const RdfBin& b : g)
    if (b.r > 4 * 2 * r) {
      tail += b.g;
      ++n;
    }
  CHECK(tail / n == Approx(1.0).margin(0.05));
  // Hard spheres: nothing closer than a diameter, a contact peak above 1 just beyond it.
  for (const RdfBin& b : g)
    if (b.r < 2 * r - 0.25 * r) CHECK(b.g == 0.0);
}
