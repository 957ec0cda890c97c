// The active-set step: projection of gravity onto the cone of admissible directions.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "core/rng.hpp"
#include "packers/drop/contact_cone.hpp"

using namespace packbed;
using namespace packbed::drop;

namespace {
Vec3 unit(double x, double y, double z) { return Vec3(x, y, z).normalized(); }
}  // namespace

TEST_CASE("contact cone: textbook cases", "[unit]") {
  // No contact: free fall.
  CHECK((project_gravity({}).direction - Vec3(0, 0, -1)).norm() < 1e-15);
  // Floor: rest on one support.
  ConeProjection floor = project_gravity({Vec3::UnitZ()});
  CHECK(floor.at_rest());
  CHECK(floor.active.size() == 1);
  // One tilted sphere: roll on it, the direction is tangent and downhill.
  const Vec3 n = unit(0.3, 0, 1);
  ConeProjection roll = project_gravity({n});
  REQUIRE(roll.active.size() == 1);
  CHECK(std::abs(roll.direction.dot(n)) < 1e-15);
  CHECK(roll.direction.z() < 0);
  // A vertical wall alone does not carry: fall along it.
  ConeProjection wall = project_gravity({Vec3::UnitX()});
  CHECK(wall.active.empty());
  CHECK((wall.direction - Vec3(0, 0, -1)).norm() < 1e-15);
  // Sphere below the equator: lost, fall.
  CHECK(project_gravity({unit(1, 0, -0.2)}).active.empty());
  // Three supports around the vertical: rest.
  std::vector<Vec3> three;
  for (int k = 0; k < 3; ++k) three.push_back(unit(std::cos(2 * M_PI * k / 3), std::sin(2 * M_PI * k / 3), 1.2));
  ConeProjection rest = project_gravity(three);
  CHECK(rest.at_rest());
  CHECK(rest.active.size() == 3);
  // Three supports all on one side: roll on the steepest pair or one.
  std::vector<Vec3> side = {unit(1, 0, 1), unit(1, 0.3, 1), unit(1, -0.3, 1)};
  CHECK(!project_gravity(side).at_rest());
  // A sphere on one sphere leaning on a vertical wall: rolls along the wall (both active).
  ConeProjection lean = project_gravity({unit(-0.5, 0.2, 1), Vec3::UnitX()});
  CHECK(lean.active.size() == 2);
  CHECK(!lean.at_rest());
}

TEST_CASE("contact cone: projection satisfies the Moreau conditions on random contact sets",
          "[unit]") {
  Rng rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Vec3> normals;
    const int m = 1 + static_cast<int>(rng.below(5));
    for (int k = 0; k < m; ++k) {
      const double z = rng.uniform(-0.5, 1), phi = rng.uniform(0, 2 * M_PI), s = std::sqrt(1 - z * z);
      normals.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
    }
    const ConeProjection p = project_gravity(normals);
    const Vec3 v = p.direction;
    // Admissible: no contact is pushed into.
    for (const Vec3& n : normals) CHECK(n.dot(v) >= -1e-7 * std::max(1.0, v.norm()));
    // Gravity minus the motion is a non-negative combination of the active normals, orthogonal to v.
    Vec3 reaction = Vec3::Zero();
    for (std::size_t a = 0; a < p.active.size(); ++a) {
      CHECK(p.multipliers[a] > 0);
      reaction += p.multipliers[a] * normals[static_cast<std::size_t>(p.active[a])];
    }
    CHECK((Vec3(0, 0, -1) + reaction - v).norm() < 1e-8);
    CHECK(std::abs(v.dot(reaction)) < 1e-8);
    // Descent: the motion never goes up.
    CHECK(v.z() <= 1e-12);
  }
}
