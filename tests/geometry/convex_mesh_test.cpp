// Icospheres, cut spheres and cylinders: closed and outward, and their volumes within the bound the
// tessellation allows (an inscribed polyhedron lies between the sphere and the ball of its smallest
// face-plane distance), converging as the resolution grows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/convex_mesh.hpp"
#include "tests/mesh_checks.hpp"

using namespace packbed;
using testing::closed_and_oriented;

namespace {

double ball(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
double cap(double r, double h) { return M_PI * h * h * (3 * r - h) / 3; }

// Smallest distance from `centre` to the plane of any triangle: the polyhedron (convex, containing
// the centre) holds the ball of that radius.
double inner_radius(const TriangleMesh& m, const Vec3& centre) {
  double rho = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.size(); ++t)
    rho = std::min(rho, triangle_normal(m, t).dot(m.vertices[m.triangles[t][0]] - centre));
  return rho;
}

}  // namespace

TEST_CASE("icosphere: closed, outward, 20 * 4^n triangles, volume within the inscribed bound", "[unit]") {
  const Vec3 c(0.01, -0.02, 0.3);
  const double r = 0.0015;
  double previous_error = INFINITY;
  for (int n = 0; n <= 5; ++n) {
    const TriangleMesh m = icosphere(c, r, n);
    INFO("subdivisions " << n);
    CHECK(m.size() == icosphere_triangles(n));
    CHECK(m.size() == 20u * static_cast<std::size_t>(std::pow(4, n)));
    CHECK(closed_and_oriented(m));
    for (const Vec3& v : m.vertices) CHECK((v - c).norm() == Approx(r).epsilon(1e-12));
    const double v = enclosed_volume(m), rho = inner_radius(m, c);
    CHECK(rho > 0);
    CHECK(v <= ball(r));
    CHECK(v >= ball(rho) * (1 - 1e-12));
    const double error = ball(r) - v;
    CHECK(error < previous_error / 3);  // ~4x per level: the error goes with the edge length squared
    previous_error = error;
  }
  // The default resolution of `export stl` (3): under 1 % of the volume.
  CHECK(1 - enclosed_volume(icosphere(c, r, 3)) / ball(r) < 0.01);
}

TEST_CASE("cut_by_planes: one cap off, volume between the bounds of the cut ball, converging", "[unit]") {
  const Vec3 c(0, 0, 0.002);
  const double r = 0.001, h = 0.0002;  // cap height
  const CutPlane plane{Vec3(1, 1, 1).normalized(), Vec3(1, 1, 1).normalized().dot(c) + r - h};
  double previous_error = INFINITY;
  for (int n = 1; n <= 5; ++n) {
    const TriangleMesh sphere = icosphere(c, r, n);
    const TriangleMesh m = cut_by_planes(sphere, {plane});
    INFO("subdivisions " << n);
    CHECK(closed_and_oriented(m));
    for (const Vec3& v : m.vertices) CHECK(plane.normal.dot(v) <= plane.offset + 1e-15);
    const double rho = inner_radius(sphere, c), v = enclosed_volume(m);
    const double exact = ball(r) - cap(r, h);
    CHECK(v <= exact);
    CHECK(v >= ball(rho) - cap(rho, rho - (r - h)) - 1e-20);
    CHECK(exact - v < previous_error / 3);
    previous_error = exact - v;
  }
}

TEST_CASE("cut_by_planes: planes through vertices, two opposite caps, crossing lids", "[unit]") {
  const Vec3 c = Vec3::Zero();
  const TriangleMesh sphere = icosphere(c, 1.0, 3);
  SECTION("a plane through a ring of vertices (z = 0) halves the icosphere exactly") {
    const TriangleMesh m = cut_by_planes(sphere, {{Vec3::UnitZ(), 0.0}});
    CHECK(closed_and_oriented(m));
    CHECK(enclosed_volume(m) == Approx(enclosed_volume(sphere) / 2).epsilon(1e-12));
  }
  SECTION("two caps on opposite sides remove their volumes separately") {
    const TriangleMesh m = cut_by_planes(sphere, {{Vec3::UnitX(), 0.8}, {-Vec3::UnitX(), 0.7}});
    CHECK(closed_and_oriented(m));
    const TriangleMesh fine = cut_by_planes(icosphere(c, 1.0, 6), {{Vec3::UnitX(), 0.8}, {-Vec3::UnitX(), 0.7}});
    CHECK(enclosed_volume(fine) == Approx(ball(1) - cap(1, 0.2) - cap(1, 0.3)).epsilon(2e-3));
  }
  SECTION("lids that cross inside the sphere stay closed and convex") {
    const std::vector<CutPlane> planes{{Vec3::UnitX(), 0.2}, {Vec3::UnitY(), 0.3}, {Vec3(1, 1, 0).normalized(), 0.1}};
    const TriangleMesh m = cut_by_planes(sphere, planes);
    CHECK(closed_and_oriented(m));
    for (const CutPlane& p : planes)
      for (const Vec3& v : m.vertices) CHECK(p.normal.dot(v) <= p.offset + 1e-12);
    CHECK(enclosed_volume(m) < enclosed_volume(cut_by_planes(sphere, {planes[0]})));
  }
  SECTION("a plane that misses leaves the sphere as it is") {
    const TriangleMesh m = cut_by_planes(sphere, {{Vec3::UnitZ(), 1.5}});
    CHECK(m.size() == sphere.size());
  }
}

TEST_CASE("cylinder_between: closed, outward, the prism's volume", "[unit]") {
  const Vec3 a(0.01, 0.02, 0.03), b(0.012, 0.019, 0.0335);
  const double r = 0.0002;
  for (int segments : {3, 8, 24}) {
    const TriangleMesh m = cylinder_between(a, b, r, segments);
    CHECK(closed_and_oriented(m));
    CHECK(m.size() == 4u * static_cast<std::size_t>(segments));
    const double area = segments / 2.0 * r * r * std::sin(2 * M_PI / segments);
    CHECK(enclosed_volume(m) == Approx(area * (b - a).norm()).epsilon(1e-10));
  }
}
