// Friction benchmarks: sliding to rolling on a floor, rolling vs slipping on an incline, the Coulomb
// cone of the tangential law.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

namespace {

const double kR = 1.5e-3;

// Sphere resting on the floor at its static Hertz overlap under gravity g_normal.
Stepper<HertzHistory> sphere_on_floor(double mu, const Vec3& gravity, double dt) {
  const auto pw = params(mu, 0.5);
  Stepper<HertzHistory> s(floor_only(), pw, pw, settings(dt, gravity), 1);
  const double m = mass_of(kR), g_n = -gravity.z();
  const double y_star = effective_youngs_modulus(glass(), glass());
  const double delta = std::pow(3 * m * g_n / (4 * y_star * std::sqrt(kR)), 2.0 / 3.0);
  s.add(Vec3(0, 0, kR - delta), Vec3::Zero(), kR, glass().density);
  return s;
}

}  // namespace

TEST_CASE("A sphere sliding on the floor starts rolling at 2 v0 / (7 mu g) with 5/7 v0", "[physics]") {
  const double mu = 0.3, g = 9.81, v0 = 0.5;
  const double dt = 0.1 * rayleigh_time(glass(), kR);
  auto s = sphere_on_floor(mu, Vec3(0, 0, -g), dt);
  // Set-up force evaluation at rest, then launch: a contact that is born sliding would get one
  // uncapped damping impulse from the set-up evaluation (xi = 0 counts as sticking).
  s.compute_forces();
  s.particles().velocity(0, 0) = v0;
  const double t_roll = 2 * v0 / (7 * mu * g);
  const double m = mass_of(kR);
  double t_rolling = -1;
  double worst_cone = 0;  // |F_t| / (mu F_n) - 1, must stay <= 0
  double sliding_ratio = 0;
  while (s.time() < 1.5 * t_roll) {
    s.step();
    const auto& p = s.particles();
    const double slip = p.velocity(0, 0) - kR * p.angular_velocity(1, 0);
    const double f_t = std::hypot(p.force(0, 0), p.force(1, 0));
    const double f_n = p.force(2, 0) + m * g;
    worst_cone = std::max(worst_cone, f_t / (mu * f_n) - 1);
    if (t_rolling < 0) {
      if (s.time() > 0.1 * t_roll && s.time() < 0.9 * t_roll) {
        // Sliding: v = v0 - mu g t, and the friction sits on the Coulomb cone.
        REQUIRE(p.velocity(0, 0) == Approx(v0 - mu * g * s.time()).epsilon(2e-3));
        sliding_ratio = f_t / (mu * f_n);
      }
      if (slip < 1e-3 * v0) t_rolling = s.time();
    }
  }
  CHECK(t_rolling == Approx(t_roll).epsilon(0.01));
  CHECK(s.particles().velocity(0, 0) == Approx(5.0 / 7.0 * v0).epsilon(2e-3));
  CHECK(worst_cone <= 1e-9);
  CHECK(sliding_ratio == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("On an incline a sphere rolls without slip iff tan(theta) <= 3.5 mu", "[physics]") {
  const double mu = 0.2, g = 9.81;
  const double dt = 0.1 * rayleigh_time(glass(), kR);
  for (double factor : {0.8, 1.25}) {
    const double theta = std::atan(3.5 * mu * factor);
    // Tilted gravity on a level floor is the incline.
    auto s = sphere_on_floor(mu, Vec3(g * std::sin(theta), 0, -g * std::cos(theta)), dt);
    const double t_end = 0.03;
    while (s.time() < t_end) s.step();
    const auto& p = s.particles();
    const double v = p.velocity(0, 0), slip = v - kR * p.angular_velocity(1, 0);
    INFO("tan(theta) / (3.5 mu) = " << factor << ", v = " << v << ", slip = " << slip);
    if (factor < 1) {
      CHECK(v == Approx(5.0 / 7.0 * g * std::sin(theta) * s.time()).epsilon(5e-3));
      CHECK(std::abs(slip) < 1e-3 * v);
    } else {
      CHECK(v == Approx(g * (std::sin(theta) - mu * std::cos(theta)) * s.time()).epsilon(5e-3));
      // Slip grows as (a - 5/2 mu g cos(theta)) t ... i.e. clearly non-zero.
      const double slip_expected = (g * std::sin(theta) - 3.5 * mu * g * std::cos(theta)) * s.time();
      CHECK(slip == Approx(slip_expected).epsilon(0.02));
    }
  }
}

TEST_CASE("Tangential law: a sliding contact sits on the cone |F_t| = mu F_n and stores xi = -F_t / k_t",
          "[unit]") {
  Rng rng(7);
  TangentialHistory::Params tp;
  tp.shear_star = effective_shear_modulus(glass(), glass());
  tp.beta = damping_beta(0.7);
  tp.friction = 0.4;
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ContactGeometry g;
    g.normal = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    g.overlap = rng.uniform(1e-8, 1e-5);
    g.r_eff = 1e-3;
    g.m_eff = 1e-5;
    NormalHertz::Params np{effective_youngs_modulus(glass(), glass()), tp.beta, true};
    const auto nr = NormalHertz::evaluate(np, g, rng.uniform(-0.1, 0.1));
    Vec3 xi(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    xi *= rng.uniform(0, 2e-5);
    const Vec3 v_t(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    const double dt = 1e-6;
    Vec3 spring = xi + v_t * dt;
    spring -= spring.dot(g.normal) * g.normal;  // what the law must project to
    const Vec3 f_t = TangentialHistory::evaluate(tp, g, nr, v_t, xi, dt);
    REQUIRE(std::abs(xi.dot(g.normal)) <= 1e-12 * (xi.norm() + 1e-30));
    const double k_t = 8 * tp.shear_star * nr.sqrt_rd;
    const double cone = tp.friction * nr.force;
    if (k_t * spring.norm() > cone) {
      ++sliding;
      REQUIRE(f_t.norm() == Approx(cone).epsilon(1e-12));
      REQUIRE((xi + f_t / k_t).norm() <= 1e-9 * xi.norm());
      if (cone > 0) REQUIRE((f_t.normalized() + spring.normalized()).norm() <= 1e-9);  // opposes the spring
    } else {
      ++sticking;
      // Sticking: spring plus damping, as LIGGGHTS (the damping term is not capped).
      const double gamma_t = -kTwoSqrtFiveSixths * tp.beta * std::sqrt(k_t * g.m_eff);
      REQUIRE((f_t - (-k_t * spring - gamma_t * v_t)).norm() <= 1e-9 * f_t.norm());
      REQUIRE((xi - spring).norm() <= 1e-15);
    }
  }
  CHECK(sliding > 100);
  CHECK(sticking > 100);
}

TEST_CASE("A sphere slides down a plate's face and along its end edge at g (sin - mu cos)", "[physics]") {
  // The walls of the walled beds, against the exact answer LIGGGHTS also gives for its STL plates
  // (bench/liggghts/edge_contact): gravity at 45 degrees into a vertical plate, mu = 0.19, so the
  // sphere slides (tan 45 > 3.5 mu) with a_z = g / sqrt 2 (1 - mu) and spins up at 5/2 mu g_n / r.
  const double mu = 0.19, g = 9.81, g_n = g / std::sqrt(2.0);
  const double dt = 0.1 * rayleigh_time(glass(), kR);
  WallSet walls = no_walls();
  walls.walls.push_back(Plate{0.0, 0.01, 0.05, 0.0, 0.1});  // along +x from r = 10 mm, volume-less
  const double y_star = effective_youngs_modulus(glass(), glass());
  const double delta = std::pow(3 * mass_of(kR) * g_n / (4 * y_star * std::sqrt(kR)), 2.0 / 3.0);
  struct Case {
    const char* name;
    Vec3 start, gravity;
  };
  for (const Case& c : {Case{"face", Vec3(0.03, kR - delta, 0.05), Vec3(0, -g_n, -g_n)},
                        Case{"end edge", Vec3(0.01 - (kR - delta), 0, 0.05), Vec3(g_n, 0, -g_n)}}) {
    INFO(c.name);
    const auto pw = params(mu, 0.5);
    Stepper<HertzHistory> s(walls, pw, pw, settings(dt, c.gravity), 1);
    s.add(c.start, Vec3::Zero(), kR, glass().density);
    while (s.time() < 0.02) s.step();
    const auto& p = s.particles();
    CHECK(p.velocity(2, 0) == Approx(-g_n * (1 - mu) * s.time()).epsilon(5e-3));
    CHECK(p.angular_velocity.col(0).norm() == Approx(2.5 * mu * g_n / kR * s.time()).epsilon(5e-3));
  }
}
