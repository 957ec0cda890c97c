// The end-of-pour projection's sweeps on their own: a chain of three spheres whose answer is known.
#include <catch2/catch.hpp>

#include "packers/rigid/grouped_projection.hpp"

using namespace packbed;
using packbed::rigid::GroupedProjection;
using packbed::rigid::SweepGroups;

namespace {

double overlap(const GroupedProjection::Body& a, const GroupedProjection::Body& b) {
  return a.r + b.r - (a.x - b.x).norm();
}

}  // namespace

// Sphere 1 is pressed into sphere 0; sphere 2 just touches sphere 1. The pair (1, 2) comes first
// in the sweep and is found clear; the push of (0, 1) after it then moves sphere 1 into sphere 2.
// The next sweep must check (1, 2) again although it was clear: a pass over pairs found clear that
// counted the move of the same sweep as seen would stop with spheres 1 and 2 overlapping.
TEST_CASE("rigid final projection: a clear pair is checked again once a later push of its sweep moves a sphere",
          "[physics]") {
  const double r = 1.0, tolerance_rel = 1e-9;
  GroupedProjection projection;
  projection.bodies() = {{Vec3(0, 0, 0), r, 1.0}, {Vec3(1.9, 0, 0), r, 1.0}, {Vec3(3.9, 0, 0), r, 1.0}};
  projection.pairs() = {{1, 2}, {0, 1}};
  std::int64_t pushes = 0;
  const int sweeps = projection.run(SweepGroups{{0, 2}, {0, 1}}, WallSet{}, 100, tolerance_rel, 1, pushes);
  const std::vector<GroupedProjection::Body>& bodies = projection.bodies();
  CHECK(sweeps > 2);  // the first sweep pushes (0, 1) only, the second (1, 2)
  CHECK(sweeps < 100);
  CHECK(pushes >= 2);
  CHECK(overlap(bodies[0], bodies[1]) <= tolerance_rel * r);
  CHECK(overlap(bodies[1], bodies[2]) <= tolerance_rel * r);
  // Pushes between equal masses move the centre of mass nowhere.
  CHECK((bodies[0].x + bodies[1].x + bodies[2].x).x() / 3 == Approx((0 + 1.9 + 3.9) / 3).epsilon(1e-12));
}
