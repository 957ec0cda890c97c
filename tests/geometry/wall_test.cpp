// Closest point, normal and signed distance of every wall shape: hand-computed cases, then random
// points against an independent inside predicate and against dense sampling of the free surface.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "geometry/wall.hpp"
#include "tests/geometry/geometry_fixtures.hpp"

using namespace packbed;
using Catch::Matchers::WithinAbs;

namespace {

void check(const Wall& w, const Vec3& x, const Vec3& point, const Vec3& normal, double distance) {
  const WallPoint c = closest_point(w, x);
  INFO(describe(w) << " at x = " << x.transpose());
  CHECK_THAT(c.distance, WithinAbs(distance, 1e-12));
  CHECK_THAT(signed_distance(w, x), WithinAbs(distance, 1e-12));
  CHECK((c.point - point).norm() < 1e-12);
  CHECK((c.normal - normal).norm() < 1e-12);
}

}  // namespace

TEST_CASE("floor and outer wall: closed form", "[unit]") {
  check(Floor{}, {1, 2, 0.3}, {1, 2, 0}, {0, 0, 1}, 0.3);
  check(Floor{}, {1, 2, -0.1}, {1, 2, 0}, {0, 0, 1}, -0.1);
  check(OuterWall{2.0}, {1, 0, 5}, {2, 0, 5}, {-1, 0, 0}, 1.0);
  check(OuterWall{2.0}, {0, -0.5, 1}, {0, -2, 1}, {0, 1, 0}, 1.5);
  check(OuterWall{2.0}, {3, 0, 0}, {2, 0, 0}, {-1, 0, 0}, -1.0);
  check(OuterWall{2.0}, {0, 0, 1}, {2, 0, 1}, {-1, 0, 0}, 2.0);  // axis: deterministic +x
}

TEST_CASE("volume-less tube: both faces, over the rim, on the sheet", "[unit]") {
  const Tube w{1.0, 1.0, 2.0};
  check(w, {0.7, 0, 1}, {1, 0, 1}, {-1, 0, 0}, 0.3);      // inside face
  check(w, {0, 0.7, 1}, {0, 1, 1}, {0, -1, 0}, 0.3);
  check(w, {1.2, 0, 1}, {1, 0, 1}, {1, 0, 0}, 0.2);       // outside face
  check(w, {1.3, 0, 2.4}, {1, 0, 2}, {0.6, 0, 0.8}, 0.5); // over the rim, outside
  check(w, {0.7, 0, 2.4}, {1, 0, 2}, {-0.6, 0, 0.8}, 0.5);// over the rim, inside
  check(w, {1, 0, 2.5}, {1, 0, 2}, {0, 0, 1}, 0.5);       // straight above the rim
  check(w, {1, 0, 1}, {1, 0, 1}, {1, 0, 0}, 0.0);         // on the sheet: the outer face
  check(w, {0, 0, 1}, {1, 0, 1}, {-1, 0, 0}, 1.0);        // on the axis: deterministic +x
}

TEST_CASE("thick tube: faces, top, rims, inside", "[unit]") {
  const Tube w{1.0, 1.2, 2.0};
  check(w, {0.8, 0, 1}, {1, 0, 1}, {-1, 0, 0}, 0.2);
  check(w, {1.5, 0, 1}, {1.2, 0, 1}, {1, 0, 0}, 0.3);
  check(w, {0, 1.5, 1}, {0, 1.2, 1}, {0, 1, 0}, 0.3);
  check(w, {1.1, 0, 2.3}, {1.1, 0, 2}, {0, 0, 1}, 0.3);
  check(w, {0.7, 0, 2.4}, {1, 0, 2}, {-0.6, 0, 0.8}, 0.5);
  check(w, {1.5, 0, 2.4}, {1.2, 0, 2}, {0.6, 0, 0.8}, 0.5);
  check(w, {1.05, 0, 1}, {1, 0, 1}, {-1, 0, 0}, -0.05);
  check(w, {1.16, 0, 1}, {1.2, 0, 1}, {1, 0, 0}, -0.04);
  check(w, {1.1, 0, 1.95}, {1.1, 0, 2}, {0, 0, 1}, -0.05);
  // Near the bottom the floor is below: leave sideways, not downwards.
  check(w, {1.04, 0, 0.01}, {1, 0, 0.01}, {-1, 0, 0}, -0.04);
  check(w, {1.1, 0, 2.0}, {1.1, 0, 2}, {0, 0, 1}, 0.0);  // on the top face
}

TEST_CASE("volume-less plate: faces, inner edge, top edge", "[unit]") {
  const Plate w{0.0, 0.5, 3.0, 0.0, 2.0};
  check(w, {1, 0.3, 1}, {1, 0, 1}, {0, 1, 0}, 0.3);
  check(w, {1, -0.3, 1}, {1, 0, 1}, {0, -1, 0}, 0.3);
  check(w, {0.2, 0, 1}, {0.5, 0, 1}, {-1, 0, 0}, 0.3);
  check(w, {0.2, 0.4, 1}, {0.5, 0, 1}, {-0.6, 0.8, 0}, 0.5);
  check(w, {1, 0.3, 2.4}, {1, 0, 2}, {0, 0.6, 0.8}, 0.5);
  check(w, {0.2, 0, 2.4}, {0.5, 0, 2}, {-0.6, 0, 0.8}, 0.5);  // corner of inner and top edge
  check(w, {1, 0, 1}, {1, 0, 1}, {0, 1, 0}, 0.0);
  const Plate q{M_PI / 2, 0.5, 3.0, 0.0, 2.0};  // along +y: v points to -x
  check(q, {0.3, 1, 1}, {0, 1, 1}, {1, 0, 0}, 0.3);
  check(q, {-0.3, 1, 1}, {0, 1, 1}, {-1, 0, 0}, 0.3);
}

TEST_CASE("thick plate: faces, edges, inside", "[unit]") {
  const Plate w{0.0, 0.5, 3.0, 0.1, 2.0};
  check(w, {1, 0.4, 1}, {1, 0.1, 1}, {0, 1, 0}, 0.3);
  check(w, {1, -0.4, 1}, {1, -0.1, 1}, {0, -1, 0}, 0.3);
  check(w, {0.2, 0.05, 1}, {0.5, 0.05, 1}, {-1, 0, 0}, 0.3);
  check(w, {0.2, 0.5, 1}, {0.5, 0.1, 1}, {-0.6, 0.8, 0}, 0.5);
  check(w, {1, 0.4, 2.4}, {1, 0.1, 2}, {0, 0.6, 0.8}, 0.5);
  check(w, {1, 0.05, 2.3}, {1, 0.05, 2}, {0, 0, 1}, 0.3);
  check(w, {1, 0.07, 1}, {1, 0.1, 1}, {0, 1, 0}, -0.03);
  check(w, {1, -0.08, 1}, {1, -0.1, 1}, {0, -1, 0}, -0.02);
  check(w, {0.52, 0, 1}, {0.5, 0, 1}, {-1, 0, 0}, -0.02);
  check(w, {1, 0.02, 0.01}, {1, 0.1, 0.01}, {0, 1, 0}, -0.08);  // not out through the floor
  check(w, {2.99, 0.05, 1}, {2.99, 0.1, 1}, {0, 1, 0}, -0.05);  // not out through the outer wall
  const Plate q{M_PI / 4, 0.0, 3.0, 0.1, 2.0};
  const Vec3 eu(std::sqrt(0.5), std::sqrt(0.5), 0), ev(-std::sqrt(0.5), std::sqrt(0.5), 0);
  check(q, 1.0 * eu + 0.4 * ev + Vec3(0, 0, 1), 1.0 * eu + 0.1 * ev + Vec3(0, 0, 1), ev, 0.3);
}

namespace {

// Points on the free faces (not the bottom, not a plate's outer end) with spacing <= delta, within
// the angular window |phi| <= phi_max for tubes.
std::vector<Vec3> sample_surface(const Tube& w, double delta, double phi_max) {
  std::vector<Vec3> pts;
  auto cylinder = [&](double rho) {
    const int na = static_cast<int>(std::ceil(2 * phi_max * rho / delta)), nz = static_cast<int>(std::ceil(w.z_top / delta));
    for (int i = 0; i <= na; ++i)
      for (int j = 0; j <= nz; ++j) {
        const double phi = -phi_max + 2 * phi_max * i / na;
        pts.emplace_back(rho * std::cos(phi), rho * std::sin(phi), w.z_top * j / nz);
      }
  };
  cylinder(w.r_inner);
  if (w.r_outer > w.r_inner) {
    cylinder(w.r_outer);
    const int nr = static_cast<int>(std::ceil((w.r_outer - w.r_inner) / delta));
    const int na = static_cast<int>(std::ceil(2 * phi_max * w.r_outer / delta));
    for (int i = 0; i <= nr; ++i)
      for (int j = 0; j <= na; ++j) {
        const double rho = w.r_inner + (w.r_outer - w.r_inner) * i / nr, phi = -phi_max + 2 * phi_max * j / na;
        pts.emplace_back(rho * std::cos(phi), rho * std::sin(phi), w.z_top);
      }
  }
  return pts;
}

std::vector<Vec3> sample_surface(const Plate& w, double delta) {
  std::vector<Vec3> pts;
  const Vec3 eu(std::cos(w.angle), std::sin(w.angle), 0), ev(-eu.y(), eu.x(), 0), ez(0, 0, 1);
  auto patch = [&](Vec3 origin, Vec3 e1, double l1, Vec3 e2, double l2) {
    const int n1 = std::max(1, static_cast<int>(std::ceil(l1 / delta))), n2 = std::max(1, static_cast<int>(std::ceil(l2 / delta)));
    for (int i = 0; i <= n1; ++i)
      for (int j = 0; j <= n2; ++j) pts.push_back(origin + (l1 * i / n1) * e1 + (l2 * j / n2) * e2);
  };
  const double h = w.half_thickness, L = w.r_outer - w.r_inner;
  patch(w.r_inner * eu + h * ev, eu, L, ez, w.z_top);
  if (h > 0) {
    patch(w.r_inner * eu - h * ev, eu, L, ez, w.z_top);
    patch(w.r_inner * eu - h * ev, ev, 2 * h, ez, w.z_top);
    patch(w.r_inner * eu - h * ev + w.z_top * ez, eu, L, ev, 2 * h);
  }
  return pts;
}

double sampled_distance(const std::vector<Vec3>& pts, const Vec3& x) {
  double best = 1e300;
  for (const Vec3& p : pts) best = std::min(best, (p - x).squaredNorm());
  return std::sqrt(best);
}

// The closest point is on the solid, at |distance| from x, and the normal points from it towards x
// (outside) or out of the solid through the face it names (inside).
void check_consistent(const Wall& w, const Vec3& x) {
  const WallPoint c = closest_point(w, x);
  INFO(describe(w) << " at x = " << x.transpose() << ", distance " << c.distance);
  REQUIRE(test::inside_solid(w, c.point, 1e-12));
  CHECK(std::abs(c.normal.norm() - 1) < 1e-12);
  CHECK(std::abs((x - c.point).norm() - std::abs(c.distance)) < 1e-12);
  CHECK((c.distance < 0) == (test::inside_solid(w, x, 0) && c.distance != 0));
  if (c.distance > 0) CHECK((x - c.point - c.distance * c.normal).norm() < 1e-12);
  if (c.distance < 0) {
    CHECK((c.point - x + c.distance * c.normal).norm() < 1e-12);
    CHECK_FALSE(test::inside_solid(w, c.point + 1e-9 * c.normal, 0));
  }
}

}  // namespace

TEST_CASE("tubes: closest point on the solid and distance vs dense surface sampling", "[unit]") {
  Rng rng(11);
  const double delta = 0.004, phi_max = 0.9;
  for (const Tube& w : {Tube{1.0, 1.0, 1.0}, Tube{1.0, 1.2, 1.0}}) {
    const std::vector<Vec3> pts = sample_surface(w, delta, phi_max);
    int inside = 0;
    for (int k = 0; k < 300; ++k) {
      const double rho = rng.uniform(0.5, 1.7), phi = rng.uniform(-0.3, 0.3), z = rng.uniform(0.01, 1.5);
      const Vec3 x(rho * std::cos(phi), rho * std::sin(phi), z);
      check_consistent(w, x);
      const double d = signed_distance(w, x), bf = sampled_distance(pts, x);
      INFO(describe(w) << " at " << x.transpose());
      CHECK(bf >= std::abs(d) - 1e-12);
      CHECK(bf <= std::abs(d) + delta);
      inside += d < 0;
    }
    if (w.r_outer > w.r_inner) CHECK(inside > 10);
  }
}

TEST_CASE("plates: closest point on the solid and distance vs dense surface sampling", "[unit]") {
  Rng rng(12);
  const double delta = 0.004;
  for (const Plate& w : {Plate{0.7, 0.5, 2.0, 0.0, 1.0}, Plate{2.0, 0.5, 2.0, 0.15, 1.0}, Plate{4.0, 0.0, 2.0, 0.1, 1.0}}) {
    const std::vector<Vec3> pts = sample_surface(w, delta);
    const Vec3 eu(std::cos(w.angle), std::sin(w.angle), 0), ev(-eu.y(), eu.x(), 0);
    int inside = 0;
    for (int k = 0; k < 300; ++k) {
      const double u = rng.uniform(w.r_inner - 0.5, w.r_outer - 0.05), v = rng.uniform(-0.6, 0.6), z = rng.uniform(0.01, 1.5);
      const Vec3 x = u * eu + v * ev + Vec3(0, 0, z);
      check_consistent(w, x);
      const double d = signed_distance(w, x), bf = sampled_distance(pts, x);
      INFO(describe(w) << " at " << x.transpose());
      CHECK(bf >= std::abs(d) - 1e-12);
      CHECK(bf <= std::abs(d) + delta);
      inside += d < 0;
    }
    if (w.half_thickness > 0) CHECK(inside > 10);
  }
}

TEST_CASE("floor and outer wall: closest point on the solid for random points", "[unit]") {
  Rng rng(13);
  for (int k = 0; k < 500; ++k) {
    const Vec3 x(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 2));
    check_consistent(Floor{}, x);
    check_consistent(OuterWall{2.0}, x);
    CHECK_THAT(signed_distance(OuterWall{2.0}, x), WithinAbs(2.0 - std::hypot(x.x(), x.y()), 1e-12));
  }
}
