// Contact treatments: the porosity change of shrink is the analytic (1 - F)^3 prediction; caps cut
// where the rule says and remove the cap volumes (the meshed bodies agree within the tessellation);
// the bridge volume outside the spheres matches a direct integration.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "geometry/convex_mesh.hpp"
#include "porosity/contact_treatment.hpp"
#include "tests/mesh_checks.hpp"

using namespace packbed;
using namespace packbed::porosity;

namespace {

Packing packing_of(const std::vector<Vec3>& c, const std::vector<double>& r) {
  Packing p;
  p.centres.resize(3, static_cast<Eigen::Index>(c.size()));
  p.radii.resize(static_cast<Eigen::Index>(r.size()));
  for (std::size_t i = 0; i < c.size(); ++i) {
    p.centres.col(static_cast<Eigen::Index>(i)) = c[i];
    p.radii[static_cast<Eigen::Index>(i)] = r[i];
  }
  return p;
}

WallSet container(double radius, double height) {
  WallSet w;
  w.radius = radius;
  w.height = height;
  w.walls = {Floor{}, OuterWall{radius}};
  return w;
}

AnalysisReport bed_report(double porosity, double z_min, double z_max) {
  AnalysisReport a;
  a.bulk_mean = porosity;
  a.bed_z_min = z_min;
  a.bed_z_max = z_max;
  return a;
}

double ball(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

}  // namespace

TEST_CASE("shrink: porosity change is the analytic (1 - F)^3 prediction", "[unit]") {
  std::vector<Vec3> c;
  std::vector<double> r;
  for (int i = 0; i < 200; ++i) {
    c.emplace_back(0.001 * (i % 7), 0.001 * (i % 5), 0.0005 * i);
    r.push_back(0.001 + 0.0005 * ((i * 37) % 11) / 10.0);
  }
  const Packing p = packing_of(c, r);
  for (double f : {0.01, 0.02, 0.1}) {
    const double eps = 0.4;
    const TreatedBed bed = treat_contacts(p, container(0.05, 0.2), bed_report(eps, 0.02, 0.08), {f, 0, 0});
    REQUIRE(bed.effects.size() == 1);
    CHECK(bed.effects[0].name == "shrink");
    CHECK(bed.effects[0].applied == 200);
    CHECK(bed.effects[0].porosity_change == Approx((1 - eps) * (1 - std::pow(1 - f, 3))).epsilon(1e-12));
    CHECK(bed.treated_porosity == Approx(eps + (1 - eps) * (1 - std::pow(1 - f, 3))).epsilon(1e-12));
    for (Eigen::Index i = 0; i < p.radii.size(); ++i) CHECK(bed.spheres.radii[i] == Approx(p.radii[i] * (1 - f)));
  }
}

TEST_CASE("caps: touching pair and floor contact are flattened to the gap; removed volume", "[unit]") {
  const double r = 0.001, h = 0.05, gap = h * 2 * r;
  // Two spheres touching at x = 0, the left one also resting on the floor, a third one far away.
  const Packing p = packing_of({Vec3(-r, 0, r), Vec3(r, 0, 1.5 * r), Vec3(0.01, 0.01, 0.01)}, {r, r, r});
  const TreatedBed bed = treat_contacts(p, container(0.05, 0.1), bed_report(0.4, 0.0, 0.1), {0, h, 0});
  REQUIRE(bed.effects.size() == 1);
  CHECK(bed.effects[0].applied == 3);  // the pair (two cuts) and the floor
  CHECK(bed.cuts[2].empty());
  REQUIRE(bed.cuts[0].size() == 2);
  const double d = (p.centres.col(1) - p.centres.col(0)).norm(), pair_cap = r - (d / 2 - gap / 2);
  const double removed = 2 * cap_volume(r, pair_cap) + cap_volume(r, gap);
  CHECK(bed.effects[0].volume_change == Approx(-removed).epsilon(1e-12));
  CHECK(bed.effects[0].porosity_change == Approx(0.6 * removed / (3 * ball(r))).epsilon(1e-12));
  // The flat faces are `gap` apart, the floor face `gap` above the floor.
  const CutPlane& floor_cut = bed.cuts[0][1];
  CHECK(floor_cut.normal.z() == Approx(-1.0));
  CHECK(-floor_cut.offset == Approx(gap).epsilon(1e-12));
  const CutPlane &a = bed.cuts[0][0], &b = bed.cuts[1][0];
  CHECK(a.normal.dot(b.normal) == Approx(-1.0));
  CHECK(-(a.offset + b.offset) == Approx(gap).epsilon(1e-9));
  // The meshed capped sphere: closed, its volume below the analytic one and converging to it.
  const double exact = ball(r) - cap_volume(r, pair_cap) - cap_volume(r, gap);
  double previous = INFINITY;
  for (int n = 2; n <= 5; ++n) {
    const TriangleMesh m = cut_by_planes(icosphere(p.centres.col(0), r, n), bed.cuts[0]);
    CHECK(testing::closed_and_oriented(m));
    const double error = exact - enclosed_volume(m);
    CHECK(error >= -1e-20);
    CHECK(error < previous / 3);
    previous = error;
  }
}

TEST_CASE("caps: a contact further than the gap is left alone", "[unit]") {
  const double r = 0.001, h = 0.02;
  const Packing p = packing_of({Vec3(0, 0, 0.01), Vec3(2 * r * (1 + 1.1 * h), 0, 0.01)}, {r, r});
  const TreatedBed bed = treat_contacts(p, container(0.05, 0.1), bed_report(0.4, 0.0, 0.1), {0, h, 0});
  CHECK(bed.effects[0].applied == 0);
  CHECK(bed.effects[0].porosity_change == 0.0);
}

TEST_CASE("bridges: the volume outside both spheres matches direct integration", "[unit]") {
  // Midpoint rule over the bridge cross-section, independent of the closed form.
  auto integrated = [](double ri, double rj, double d, double b) {
    const int n = 200000;
    double v = 0.0;
    for (int k = 0; k < n; ++k) {
      const double rho = (k + 0.5) * b / n;
      const double len = d - std::sqrt(ri * ri - rho * rho) - std::sqrt(rj * rj - rho * rho);
      if (len > 0) v += 2 * M_PI * rho * len * b / n;
    }
    return v;
  };
  for (const auto& [ri, rj, d, b] : {std::array<double, 4>{1.0, 1.0, 2.0, 0.2}, {1.0, 1.5, 2.5, 0.3},
                                     {1.0, 1.0, 2.02, 0.1}, {1.0, 1.0, 1.99, 0.2}, {1.0, 1.2, 2.18, 0.5}})
    CHECK(bridge_added_volume(ri, rj, d, b) == Approx(integrated(ri, rj, d, b)).epsilon(1e-6));
  CHECK(bridge_added_volume(1.0, 1.0, 1.9, 0.1) == 0.0);  // inside the lens circle
}

TEST_CASE("bridges: at contacts only (gap within 1 % of r_i + r_j), porosity falls", "[unit]") {
  const double r = 0.001;
  const Packing p = packing_of({Vec3(0, 0, 0.01), Vec3(2 * r * 1.005, 0, 0.01), Vec3(0, 2 * r * 1.02, 0.01)}, {r, r, r});
  const TreatedBed bed = treat_contacts(p, container(0.05, 0.1), bed_report(0.4, 0.0, 0.1), {0, 0, 0.2});
  REQUIRE(bed.bridges.size() == 1);
  CHECK(bed.bridges[0].i == 0);
  CHECK(bed.bridges[0].j == 1);
  CHECK(bed.bridges[0].radius == Approx(0.2 * r));
  const double added = bridge_added_volume(r, r, 2 * r * 1.005, 0.2 * r);
  CHECK(added > 0);
  CHECK(bed.effects[0].porosity_change == Approx(-0.6 * added / (3 * ball(r))).epsilon(1e-12));
}
