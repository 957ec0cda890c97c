// Sleeping in the DEM stepper (a shortcut, StepperSettings::sleep_speed): a settled sphere is frozen,
// wakes when something lands on it, and a frozen bed stays exactly where it is.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>

#include "packers/dem/dem_packer.hpp"
#include "tests/dem/dem_test_support.hpp"
#include "tests/refused_key.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;
using packbed::test::refused_key;

namespace {

// Steps until every sphere sleeps or `limit` steps have passed; returns the steps taken.
std::int64_t run_until_asleep(Stepper<HertzHistory>& s, std::int64_t limit) {
  std::int64_t steps = 0;
  while (s.sleeping() < s.size() && steps < limit) {
    s.step();
    ++steps;
  }
  return steps;
}

double hertz_overlap(double load, double r_eff) {
  const double y_star = effective_youngs_modulus(glass(), glass());
  return std::pow(3 * load / (4 * y_star * std::sqrt(r_eff)), 2.0 / 3.0);
}

}  // namespace

TEST_CASE("A sleeping sphere wakes when another lands on it, and both re-settle to the Hertz compression",
          "[physics]") {
  const double r = 1.5e-3, g = 9.81, dt = 0.1 * rayleigh_time(glass(), r);
  WallSet walls;
  walls.radius = 1.02 * r;  // a tight frictionless sleeve keeps the column upright
  walls.height = 1.0;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  StepperSettings set = settings(dt, Vec3(0, 0, -g));
  // Slow enough that a frozen sphere is still to 1e-9 m (its ringing amplitude is speed / frequency).
  set.sleep_speed = 1e-5;
  set.sleep_steps = std::llround(0.005 / dt);
  set.wake_speed = 1e-3;
  Stepper<HertzHistory> s(walls, params(0.5, 0.5), params(0.0, 0.5), set, 2);
  s.add(Vec3(0, 0, r), Vec3::Zero(), r, 2500);
  run_until_asleep(s, 200000);
  REQUIRE(s.sleeping() == 1);
  const double m = mass_of(r);
  CHECK(r - s.particles().position(2, 0) == Approx(hertz_overlap(m * g, r)).epsilon(0.01));

  // Dropped from 2 mm above the sleeper: it lands at 0.2 m/s, far above the wake speed.
  s.add(Vec3(0, 0, 3 * r + 2e-3), Vec3::Zero(), r, 2500);
  run_until_asleep(s, 400000);
  REQUIRE(s.sleeping() == 2);
  CHECK(s.wakes() >= 1);
  const auto& x = s.particles().position;
  // The floor now carries both spheres: a sleeper that had not woken would keep the overlap of one
  // weight, 2^(2/3) = 1.59 times smaller.
  CHECK(r - x(2, 0) == Approx(hertz_overlap(2 * m * g, r)).epsilon(0.01));
  CHECK(2 * r - (x(2, 1) - x(2, 0)) == Approx(hertz_overlap(m * g, r / 2)).epsilon(0.01));
  CHECK(s.kinetic_energy() == 0.0);
}

TEST_CASE("A sleeping bed does not creep: frozen spheres stay put and nothing wakes them", "[physics]") {
  // 60 spheres dropped at once into a 12 mm cylinder with friction, as a pour would leave them.
  const double r = 1e-3, g = 9.81, dt = 0.15 * rayleigh_time(glass(), r);
  WallSet walls;
  walls.radius = 6e-3;
  walls.height = 1.0;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  StepperSettings set = settings(dt, Vec3(0, 0, -g), 0.5 * r);
  set.sleep_speed = 1e-3;
  set.sleep_steps = std::llround(0.01 / dt);
  set.wake_speed = 1e-2;
  const int n = 60;
  Stepper<HertzHistory> s(walls, params(0.19, 0.93), params(0.19, 0.93), set, n);
  for (int i = 0; i < n; ++i) {
    const double angle = 2.39996 * i, radial = 3.5e-3 * std::sqrt((i % 10 + 0.5) / 10.0);
    s.add(Vec3(radial * std::cos(angle), radial * std::sin(angle), r + 2.2 * r * (i / 5)), Vec3::Zero(), r, 2500);
  }
  const std::int64_t steps = run_until_asleep(s, 600000);
  INFO("asleep " << s.sleeping() << " of " << n << " after " << steps << " steps");
  REQUIRE(s.sleeping() == n);
  const Eigen::Matrix3Xd frozen = s.particles().position.leftCols(n);
  const std::int64_t wakes = s.wakes();
  s.run(40000);  // 0.1 s
  CHECK(s.sleeping() == n);
  CHECK(s.wakes() == wakes);
  CHECK((s.particles().position.leftCols(n) - frozen).cwiseAbs().maxCoeff() == 0.0);
  // Still a bed: every sphere on the floor or on others, none left hanging.
  CHECK(s.particles().position.row(2).maxCoeff() < 14 * r);
}

TEST_CASE("A pour with sleeping is bit-identical on one and two threads and sleeps most of the bed",
          "[regression]") {
  // 700 spheres: above the stepper's 600 per thread, so a second thread really runs.
  Scene scene = small_pour_scene(DemParameters::Pouring::cloud, 700, [](Scene& s) {
    s.container.diameter = 0.040;
    s.dem.sleeping = true;
  });
  const std::vector<double> radii(700, 1e-3);
  const DemResult one = dem_pack(scene, radii, 1);
  const DemResult two = dem_pack(scene, radii, 2);
  if (omp_get_num_procs() >= 2) {
    CHECK(two.stats.threads_used == 2);
  } else {
    WARN("one processor: both runs used one thread");
  }
  REQUIRE(one.stats.settled);
  CHECK(one.stats.sleeps > 700);
  CHECK(one.stats.mean_awake_fraction < 0.9);
  CHECK(one.stats.shortcuts.size() == 1);
  CHECK(two.stats.steps == one.stats.steps);
  CHECK(two.stats.wakes == one.stats.wakes);
  CHECK((two.packing.centres - one.packing.centres).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("dem sleeping: thresholds resolved from the settling rule, bad ones refused with the key", "[unit]") {
  const Scene scene = small_pour_scene(DemParameters::Pouring::rain, 10, [](Scene& s) { s.dem.sleeping = true; });
  CHECK(scene.dem.sleep_speed == Approx(0.1 * scene.dem.settle_max_velocity));
  CHECK(scene.dem.sleep_time == scene.dem.settle_hold_time);
  CHECK(scene.dem.wake_speed == scene.dem.settle_max_velocity);
  auto resolved_with = [](const std::function<void(Scene&)>& change) {
    return [change] { small_pour_scene(DemParameters::Pouring::rain, 10, change); };
  };
  CHECK(refused_key(resolved_with([](Scene& s) { s.dem.sleep_speed = -1; })) == "dem.sleep_speed");
  CHECK(refused_key(resolved_with([](Scene& s) { s.dem.wake_speed = -1; })) == "dem.wake_speed");
  CHECK(refused_key(resolved_with([](Scene& s) {
          s.dem.sleeping = true;
          s.dem.settle_hold_time = 0;
        })) == "dem.sleep_time");
}
