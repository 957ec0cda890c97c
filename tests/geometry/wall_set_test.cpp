// build_walls and admits: the wall list of a scene, and admissibility on random spheres against a
// brute-force check written independently (points on the sphere tested against inside-the-solid
// predicates; volume-less sheets sampled near the sphere).
#include <catch2/catch.hpp>

#include <cmath>
#include <variant>
#include <vector>

#include "core/rng.hpp"
#include "geometry/wall_set.hpp"
#include "tests/geometry/geometry_fixtures.hpp"

using namespace packbed;
using test::resolved_scene;

TEST_CASE("build_walls: floor, outer wall, tubes inside out, plates by angle", "[unit]") {
  const Scene s = resolved_scene(0.12, 3, 0.001, 4, 0.002, 0.001);
  const WallSet w = build_walls(s);
  REQUIRE(w.walls.size() == 2 + 3 + 4);
  CHECK(std::holds_alternative<Floor>(w.walls[0]));
  CHECK(std::get<OuterWall>(w.walls[1]).radius == Approx(0.06 - 0.0005).epsilon(1e-15));
  const Tube& t2 = std::get<Tube>(w.walls[3]);
  CHECK(t2.r_inner == Approx(3 * 0.12 / 14 - 0.0005).epsilon(1e-15));
  CHECK(t2.r_outer == Approx(3 * 0.12 / 14 + 0.0005).epsilon(1e-15));
  const Plate& p1 = std::get<Plate>(w.walls[6]);
  CHECK(p1.angle == Approx(M_PI / 2).epsilon(1e-15));
  CHECK(p1.half_thickness == 0.001);
  CHECK(p1.r_inner == 0.001);
  CHECK(p1.r_outer == w.radius);
  CHECK(build_walls(resolved_scene(0.12, 0, 0.001, 0, 0.0)).radius == 0.06);  // no tubes: face at D/2
}

namespace {

// Points spread evenly over the unit sphere (Fibonacci lattice).
std::vector<Vec3> unit_sphere_points(int n) {
  std::vector<Vec3> pts;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1 - 2 * (k + 0.5) / n, r = std::sqrt(1 - z * z);
    pts.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return pts;
}

bool volume_less(const Wall& w) {
  if (auto t = std::get_if<Tube>(&w)) return t->r_inner == t->r_outer;
  if (auto p = std::get_if<Plate>(&w)) return p->half_thickness == 0;
  return false;
}

// Whether a volume-less sheet comes within r of x, by sampling the sheet near x with spacing step.
bool sheet_within(const Wall& w, const Vec3& x, double r, double step) {
  auto near = [&](const Vec3& p) { return (p - x).squaredNorm() < r * r; };
  const double zlo = std::max(0.0, x.z() - r), zhi = x.z() + r;
  if (auto t = std::get_if<Tube>(&w)) {
    const double phi0 = std::atan2(x.y(), x.x()), span = std::min(M_PI, 2 * r / t->r_inner);
    for (double dphi = -span; dphi <= span; dphi += step / t->r_inner)
      for (double z = zlo; z <= std::min(zhi, t->z_top); z += step)
        if (near({t->r_inner * std::cos(phi0 + dphi), t->r_inner * std::sin(phi0 + dphi), z})) return true;
    return false;
  }
  const Plate& p = std::get<Plate>(w);
  const Vec3 eu(std::cos(p.angle), std::sin(p.angle), 0);
  const double u0 = x.dot(eu);
  for (double u = std::max(p.r_inner, u0 - r); u <= std::min(p.r_outer, u0 + r); u += step)
    for (double z = zlo; z <= std::min(zhi, p.z_top); z += step)
      if (near(u * eu + Vec3(0, 0, z))) return true;
  return false;
}

bool admissible_by_brute_force(const WallSet& walls, const std::vector<Vec3>& sphere, const Vec3& x, double r) {
  for (const Wall& w : walls.walls) {
    if (volume_less(w)) {
      if (sheet_within(w, x, r, r / 100)) return false;
      continue;
    }
    if (test::inside_solid(w, x, 0)) return false;
    for (const Vec3& e : sphere)
      if (test::inside_solid(w, x + r * e, 0)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("admits vs brute force on random spheres", "[unit]") {
  // A small container so that most spheres meet some wall, rims and top edges included.
  // Plates start in the open (inner edges exposed) in the first two scenes.
  Scene thick = resolved_scene(0.03, 1, 0.002, 3, 0.001, 0.009, 0.02);
  thick.inserts.height = 0.012;
  thick.plates.height = 0.015;
  Scene thin = resolved_scene(0.03, 1, 0.0, 5, 0.0, 0.008, 0.02);
  thin.inserts.height = 0.01;
  thin.plates.height = 0.014;
  Scene mixed = resolved_scene(0.03, 1, 0.0, 4, 0.0015, 0.0, 0.02);
  mixed.plates.height = 0.016;
  const std::vector<Vec3> sphere = unit_sphere_points(6000);
  Rng rng(31);
  for (const Scene* s : {&thick, &thin, &mixed}) {
    const WallSet walls = build_walls(*s);
    int admitted = 0, rejected = 0, skipped = 0;
    for (int k = 0; k < 600; ++k) {
      const double r = rng.uniform(0.001, 0.003);
      double x, y;
      rng.in_disk(walls.radius + 0.001, x, y);
      // Every other sphere near the top of the tubes or the plates, where rims and top edges are.
      const double top = rng.uniform() < 0.5 ? s->inserts.height : s->plates.height;
      const Vec3 c(x, y, k % 2 ? rng.uniform(top - 0.003, top + 0.004) : rng.uniform(-0.001, 0.02));
      double clearance = 1e300;
      for (const Wall& w : walls.walls) clearance = std::min(clearance, signed_distance(w, c));
      if (std::abs(clearance - r) < 0.02 * r) {  // within the brute force's sampling error
        ++skipped;
        continue;
      }
      const bool fast = admits(walls, c, r);
      INFO("sphere r = " << r << " at " << c.transpose() << ", clearance " << clearance);
      CHECK(fast == admissible_by_brute_force(walls, sphere, c, r));
      (fast ? admitted : rejected)++;
    }
    CHECK(admitted > 40);
    CHECK(rejected > 40);
    CHECK(skipped < 40);
  }
}

TEST_CASE("admits: tolerance lets a sphere overlap by at most that much", "[unit]") {
  const WallSet walls = build_walls(resolved_scene(0.12, 1, 0.0, 0, 0.0));
  const double r = 0.0015, tube = 0.02;
  CHECK(admits(walls, {tube + r, 0, 0.05}, r));
  CHECK_FALSE(admits(walls, {tube + r - 1e-7, 0, 0.05}, r));
  CHECK(admits(walls, {tube + r - 1e-7, 0, 0.05}, r, 2e-7));
  CHECK_FALSE(admits(walls, {0.01, 0, r - 1e-7}, r));      // floor
  CHECK_FALSE(admits(walls, {0.06 - r + 1e-7, 0, 0.05}, r));  // outer wall
  CHECK(admits(walls, {0.06 - r, 0, 0.05}, r, 1e-12));
}
