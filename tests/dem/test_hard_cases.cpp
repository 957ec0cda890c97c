// Hard cases of the brief: thin rims, fast impacts, tall columns, huge overlaps, non-finite state.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/wall.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

TEST_CASE("A sphere inserted touching the rim of a volume-less tube rolls off and never crosses it", "[physics]") {
  const double r = 1e-3, a = 5e-3, top = 10e-3;
  WallSet walls;
  walls.radius = 10e-3;
  walls.height = 0.03;
  walls.walls = {Floor{}, OuterWall{walls.radius}, Tube{a, a, top}};
  const auto law = params(0.3, 0.7);
  Stepper<HertzHistory> s(walls, law, law, settings(0.1 * rayleigh_time(glass(), r), Vec3(0, 0, -9.81)), 1);
  // Touching the rim circle (distance exactly r), slightly outside the rim's vertical.
  const double rho = a + 0.05 * r, z = top + std::sqrt(r * r - 0.05 * r * 0.05 * r);
  s.add(Vec3(rho, 0, z), Vec3::Zero(), r, 2500);
  REQUIRE(closest_point(walls.walls[2], s.particles().position.col(0)).distance == Approx(r).epsilon(1e-12));
  double worst_side = 1;
  while (s.time() < 0.35) {  // off the rim, bounces between the walls, then rolls on the floor
    s.step();
    const Vec3 x = s.particles().position.col(0);
    worst_side = std::min(worst_side, std::hypot(x.x(), x.y()) - a);
  }
  const Vec3 x = s.particles().position.col(0);
  CHECK(worst_side > 0);  // stayed outside the tube all the way down
  CHECK(std::hypot(x.x(), x.y()) - a > 0.99 * r);
  CHECK(x.z() < 1.01 * r);  // on the floor
  CHECK(s.max_overlap_rel() < 0.01);
}

TEST_CASE("High-speed impacts on the floor do not tunnel at the default time step", "[physics]") {
  const double r = 1.6e-3, e = 0.9;
  const double dt = 0.15 * rayleigh_time(glass(), r);
  // 20 m/s already compresses this soft glass (Y = 1e8 Pa) by a third of its radius; 50 m/s goes
  // beyond the overlap cap, where the force saturates: still no tunnelling, but no Hertz rebound.
  for (double v : {5.0, 20.0, 50.0}) {
    const auto law = params(0.2, e);
    Stepper<HertzHistory> s(floor_only(), law, law, settings(dt, Vec3(0, 0, -9.81)), 1);
    s.add(Vec3(0, 0, r + 1e-4), Vec3(0.1 * v, 0, -v), r, 2500);
    double lowest = 1;
    while (s.time() < 3e-4) {
      s.step();
      lowest = std::min(lowest, s.particles().position(2, 0));
    }
    INFO("v = " << v << ", lowest centre " << lowest << ", max overlap/d " << s.max_overlap_rel());
    CHECK(lowest > 0.2 * r);
    CHECK(s.particles().velocity(2, 0) > 0);  // bounced back up
    if (v < 30) {
      CHECK(s.particles().velocity(2, 0) == Approx(e * v).epsilon(0.03));
      CHECK(s.capped_contacts() == 0);
    }
  }
}

TEST_CASE("A tall column of spheres rests on the floor with Hertz static compression", "[physics]") {
  const int n = 25;
  const double r = 1.5e-3, g = 9.81;
  WallSet walls;
  walls.radius = 1.02 * r;  // a tight frictionless sleeve keeps the column upright
  walls.height = 1.0;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  Stepper<HertzHistory> s(walls, params(0.5, 0.5), params(0.0, 0.5),
                          settings(0.1 * rayleigh_time(glass(), r), Vec3(0, 0, -g)), n);
  for (int i = 0; i < n; ++i) s.add(Vec3(0, 0, r + 2 * r * i), Vec3::Zero(), r, 2500);
  s.run(210000);  // the column's slowest compression mode needs ~0.8 s to ring down
  const auto& p = s.particles();
  const double m = mass_of(r), y_star = effective_youngs_modulus(glass(), glass());
  CHECK(s.kinetic_energy() < 1e-12);
  for (int i = 0; i < n; ++i) {
    // The contact under sphere i carries the weight of spheres i .. n-1.
    const double load = (n - i) * m * g;
    const double overlap = i == 0 ? r - p.position(2, 0) : 2 * r - (p.position(2, i) - p.position(2, i - 1));
    const double r_eff = i == 0 ? r : r / 2;
    const double hertz = std::pow(3 * load / (4 * y_star * std::sqrt(r_eff)), 2.0 / 3.0);
    INFO("contact below sphere " << i);
    CHECK(overlap == Approx(hertz).epsilon(0.01));
  }
  CHECK(p.position.topRows(2).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("A huge initial overlap is capped and does not explode", "[physics]") {
  const double r = 1e-3;
  WallSet walls;
  walls.radius = 5e-3;
  walls.height = 0.05;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  StepperSettings set = settings(0.15 * rayleigh_time(glass(), r), Vec3(0, 0, -9.81));
  set.speed_limit = 5.0;
  Stepper<HertzHistory> s(walls, params(0.3, 0.9), params(0.3, 0.9), set, 4);
  s.add(Vec3(0, 0, 2e-3), Vec3::Zero(), r, 2500);
  s.add(Vec3(0.2e-3, 0, 2e-3), Vec3::Zero(), r, 2500);   // 90 % overlap
  s.add(Vec3(0, 0, 2e-3), Vec3::Zero(), r, 2500);        // exactly on top of sphere 0
  s.add(Vec3(3e-3, 0, 0.3e-3), Vec3::Zero(), r, 2500);   // 70 % into the floor
  double fastest = 0;
  while (s.time() < 0.2) {
    s.step();
    fastest = std::max(fastest, s.max_speed());
  }
  CHECK(s.capped_contacts() > 0);
  CHECK(s.max_overlap_rel() > 0.6);
  CHECK(fastest <= 5.0 + 1e-9);
  CHECK(s.current_max_overlap_rel() < 0.01);  // separated and resting by now
  const auto& p = s.particles();
  for (int i = 0; i < s.size(); ++i) {
    CHECK(std::hypot(p.position(0, i), p.position(1, i)) < walls.radius);
    CHECK(p.position(2, i) > 0.9 * r);
  }
}

TEST_CASE("A non-finite state stops with an error naming the particle and the step", "[unit]") {
  Stepper<HertzHistory> s(floor_only(), params(0.3, 0.9), params(0.3, 0.9), settings(1e-6, Vec3(0, 0, -9.81)), 5);
  for (int i = 0; i < 5; ++i) s.add(Vec3(0.01 * i, 0, 0.005), Vec3::Zero(), 1e-3, 2500);
  s.run(10);
  s.particles().velocity(1, 3) = std::nan("");
  try {
    s.step();
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("particle 3") != std::string::npos);
    CHECK(msg.find("step 11") != std::string::npos);
  }
}
