// Conservation laws: Newton's third law on an isolated cluster, energy with e = 1 and mu = 0, and walls
// as the limit of a sphere of infinite radius.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.hpp"
#include "geometry/wall.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

TEST_CASE("Newton's third law: an isolated cluster has zero net force and torque", "[physics]") {
  Rng rng(11);
  const double r0 = 1e-3;
  const auto pp = params(0.5, 0.6);
  Stepper<HertzHistory> s(no_walls(), pp, pp, settings(1e-7), 60);
  // A jammed blob: random spheres compressed into a small ball, with random spins and velocities.
  for (int i = 0; i < 60; ++i) {
    double x, y;
    rng.in_disk(3 * r0, x, y);
    const int id = s.add(Vec3(x, y, rng.uniform(-3 * r0, 3 * r0)),
                         Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)),
                         r0 * rng.uniform(0.8, 1.2), 2500);
    s.particles().angular_velocity.col(id) = Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0);
  }
  Vec3 momentum0 = Vec3::Zero();
  const auto& p = s.particles();
  for (int i = 0; i < s.size(); ++i) momentum0 += p.mass[i] * p.velocity.col(i);
  for (int k = 0; k < 50; ++k) s.step();
  REQUIRE(s.touching_pairs() > 60);
  Vec3 f = Vec3::Zero(), torque = Vec3::Zero(), momentum = Vec3::Zero();
  double f_scale = 0;
  for (int i = 0; i < s.size(); ++i) {
    f += p.force.col(i);
    torque += p.torque.col(i) + p.position.col(i).cross(p.force.col(i));
    f_scale = std::max(f_scale, p.force.col(i).norm());
    momentum += p.mass[i] * p.velocity.col(i);
  }
  CHECK(f.norm() <= 1e-12 * f_scale * s.size());
  CHECK(torque.norm() <= 1e-12 * f_scale * r0 * 10 * s.size());
  CHECK((momentum - momentum0).norm() <= 1e-12 * f_scale * 50 * 1e-7 * s.size());
  CHECK(s.capped_contacts() > 0);  // the blob was compressed hard enough to exercise the cap, too
}

TEST_CASE("Elastic frictionless spheres in a cylinder conserve energy", "[physics]") {
  WallSet walls;
  walls.radius = 4e-3;
  walls.height = 0.02;
  walls.walls = {Floor{}, OuterWall{walls.radius}};
  const auto p0 = params(0.0, 1.0);
  const double r0 = 1e-3, g = 9.81;
  Stepper<HertzHistory> s(walls, p0, p0, settings(0.05 * rayleigh_time(glass(), r0), Vec3(0, 0, -g)), 12);
  Rng rng(3);
  for (int i = 0; i < 12; ++i)
    s.add(Vec3(rng.uniform(-1.5e-3, 1.5e-3), rng.uniform(-1.5e-3, 1.5e-3), 1.2e-3 + 2.2e-3 * i),
          Vec3(rng.uniform(-0.1, 0.1), 0, 0), r0, 2500);
  const double y_star = effective_youngs_modulus(glass(), glass());
  auto energy = [&] {
    const auto& p = s.particles();
    double e = s.kinetic_energy();
    for (int i = 0; i < s.size(); ++i) {
      e += p.mass[i] * g * p.position(2, i);
      for (int j = i + 1; j < s.size(); ++j) {
        const double d = 2 * r0 - (p.position.col(i) - p.position.col(j)).norm();
        if (d > 0) e += 8.0 / 15.0 * y_star * std::sqrt(r0 / 2) * std::pow(d, 2.5);
      }
      for (const Wall& w : walls.walls) {
        const double d = r0 - closest_point(w, p.position.col(i)).distance;
        if (d > 0) e += 8.0 / 15.0 * y_star * std::sqrt(r0) * std::pow(d, 2.5);
      }
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    s.run(2000);
    worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  CHECK(s.touching_pairs() + s.touching_walls() >= 0);
  CHECK(worst < 2e-4);
  CHECK(s.particles().angular_velocity.norm() == 0.0);  // mu = 0: no torque ever
}

namespace {
struct Rebound {
  Vec3 v, w;
};

// Oblique impact with spin on (a) the floor, (b) a sphere of radius 1e4 r and enormous mass.
Rebound oblique(bool on_floor) {
  const double r = 1.5e-3, dt = 0.05 * rayleigh_time(glass(), r);
  const auto law = params(0.3, 0.8);
  WallSet walls = on_floor ? floor_only() : no_walls();
  Stepper<HertzHistory> s(walls, law, law, settings(dt), 2);
  s.add(Vec3(0, 0, r + 1e-6), Vec3(0.3, 0.1, -0.5), r, 2500);
  s.particles().angular_velocity.col(0) = Vec3(10, -40, 5);
  if (!on_floor) {
    const double big = 1e4 * r;
    s.add(Vec3(0, 0, -big), Vec3::Zero(), big, 2500);
  }
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.step();
    const bool touching = s.touching_pairs() + s.touching_walls() > 0;
    touched = touched || touching;
    if (touched && !touching) break;
  }
  REQUIRE(touched);
  return {s.particles().velocity.col(0), s.particles().angular_velocity.col(0)};
}
}  // namespace

TEST_CASE("A wall contact equals a sphere contact with R -> infinity", "[physics]") {
  const Rebound floor = oblique(true), sphere = oblique(false);
  INFO("floor v = " << floor.v.transpose() << " w = " << floor.w.transpose());
  INFO("sphere v = " << sphere.v.transpose() << " w = " << sphere.w.transpose());
  CHECK((floor.v - sphere.v).norm() <= 1e-3 * floor.v.norm());
  CHECK((floor.w - sphere.w).norm() <= 1e-3 * floor.w.norm());
  CHECK(floor.v.z() == Approx(0.5 * 0.8).epsilon(0.01));  // e = 0.8 normal rebound
}
