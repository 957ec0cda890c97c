// Wall surfaces from the geometry layer: thick walls closed with their prism volume, volume-less walls
// open sheets, the container's outer/floor/top closing the fluid domain, and no wall face on the
// fluid side of the true wall.
#include <catch2/catch.hpp>

#include <cmath>

#include "geometry/wall_mesh.hpp"
#include "tests/geometry/geometry_fixtures.hpp"
#include "tests/mesh_checks.hpp"

using namespace packbed;
using testing::closed_and_oriented;

namespace {

const WallSurface& named(const std::vector<WallSurface>& s, const std::string& name) {
  for (const WallSurface& w : s)
    if (w.name == name) return w;
  FAIL("no surface " << name);
  return s.front();
}

double polygon_area(double circumradius, int n) { return n / 2.0 * circumradius * circumradius * std::sin(2 * M_PI / n); }

}  // namespace

TEST_CASE("wall_surfaces: thick tube and plate closed with their volumes; names", "[unit]") {
  const int n = 64;
  const Scene scene = test::resolved_scene(0.12, 2, 0.002, 3, 0.004, 0.005);
  const WallSet walls = build_walls(scene);
  const auto s = wall_surfaces(walls, n);
  REQUIRE(s.size() == walls.walls.size() + 1);  // + top
  const Tube& t2 = std::get<Tube>(walls.walls[3]);
  const WallSurface& tube = named(s, "tube_2");
  CHECK(tube.closed);
  CHECK(closed_and_oriented(tube.mesh));
  CHECK(enclosed_volume(tube.mesh) ==
        Approx(t2.z_top * (polygon_area(t2.r_outer, n) - polygon_area(circumscribed_radius(t2.r_inner, n), n)))
            .epsilon(1e-10));
  const Plate& p3 = std::get<Plate>(walls.walls[6]);
  const WallSurface& plate = named(s, "plate_3");
  CHECK(plate.closed);
  CHECK(closed_and_oriented(plate.mesh));
  CHECK(enclosed_volume(plate.mesh) ==
        Approx(2 * p3.half_thickness * (p3.r_outer - p3.r_inner) * p3.z_top).epsilon(1e-10));
  CHECK(plate.mesh.size() == 12);
  CHECK(named(s, "tube_1").closed);
  CHECK_FALSE(named(s, "outer").closed);
}

TEST_CASE("wall_surfaces: outer, floor and top close the fluid domain; no face inside the fluid", "[unit]") {
  const int n = 48;
  const WallSet walls = build_walls(test::resolved_scene(0.1, 1, 0.001, 0, 0.0));
  const auto s = wall_surfaces(walls, n);
  TriangleMesh domain;
  for (const char* name : {"outer", "floor", "top"}) {
    CHECK_FALSE(closed_and_oriented(named(s, name).mesh));  // each alone is an open patch
    append(domain, named(s, name).mesh);
  }
  CHECK(closed_and_oriented(domain));
  const double rc = circumscribed_radius(walls.radius, n);
  CHECK(enclosed_volume(domain) == Approx(walls.height * polygon_area(rc, n)).epsilon(1e-10));
  // Every outer-wall face is at least the wall radius from the axis (circumscribed polygon), and the
  // tube's outer face at most its radius (inscribed): a packing that touches a wall is outside its mesh.
  const TriangleMesh& outer = named(s, "outer").mesh;
  for (std::size_t t = 0; t < outer.size(); ++t) {
    const Vec3 nrm = triangle_normal(outer, t);
    CHECK(nrm.dot(outer.vertices[outer.triangles[t][0]]) >= walls.radius * (1 - 1e-12));
  }
  const Tube& tube = std::get<Tube>(walls.walls[2]);
  for (const Vec3& v : named(s, "tube_1").mesh.vertices) CHECK(std::hypot(v.x(), v.y()) <= tube.r_outer * (1 + 1e-12));
}

TEST_CASE("wall_surfaces: volume-less tube and plate are open sheets facing +r and +v", "[unit]") {
  const int n = 32;
  const WallSet walls = build_walls(test::resolved_scene(0.1, 1, 0.0, 2, 0.0));
  const auto s = wall_surfaces(walls, n);
  const WallSurface& tube = named(s, "tube_1");
  CHECK_FALSE(tube.closed);
  CHECK_FALSE(closed_and_oriented(tube.mesh));
  CHECK(tube.mesh.size() == 2u * n);
  const double r = std::get<Tube>(walls.walls[2]).r_inner;
  for (std::size_t t = 0; t < tube.mesh.size(); ++t) {
    const Vec3 centre = (tube.mesh.vertices[tube.mesh.triangles[t][0]] + tube.mesh.vertices[tube.mesh.triangles[t][1]] +
                         tube.mesh.vertices[tube.mesh.triangles[t][2]]) / 3;
    CHECK(triangle_normal(tube.mesh, t).dot(Vec3(centre.x(), centre.y(), 0).normalized()) > 0.99);
  }
  for (const Vec3& v : tube.mesh.vertices) CHECK(std::hypot(v.x(), v.y()) == Approx(r).epsilon(1e-12));
  const WallSurface& plate = named(s, "plate_2");  // at 180 degrees: +v is -y
  CHECK_FALSE(plate.closed);
  CHECK(plate.mesh.size() == 2);
  for (std::size_t t = 0; t < 2; ++t) CHECK(triangle_normal(plate.mesh, t).y() == Approx(-1.0));
}
