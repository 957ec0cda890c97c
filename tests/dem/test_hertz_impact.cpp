// Analytic tests of the contact law in binary impacts (Chung & Ooi 2011 style benchmarks).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tests/dem/dem_test_support.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

namespace {

struct Impact {
  double max_overlap = 0, contact_time = 0, rebound_speed = 0;
  std::vector<double> overlaps, forces;  // normal force on sphere 0 along the line of centres
};

// Two equal spheres approaching head-on along x at relative speed v, no gravity.
Impact head_on(double r, double v, const HertzHistory::Params& p, double dt) {
  Stepper<HertzHistory> s(no_walls(), p, p, settings(dt), 2);
  s.add(Vec3(-r - 1e-6, 0, 0), Vec3(0.5 * v, 0, 0), r, glass().density);
  s.add(Vec3(r + 1e-6, 0, 0), Vec3(-0.5 * v, 0, 0), r, glass().density);
  Impact out;
  bool started = false;
  double t0 = 0;
  for (int k = 0; k < 2000000; ++k) {
    s.step();
    const auto& q = s.particles();
    const double overlap = 2 * r - (q.position.col(1) - q.position.col(0)).norm();
    if (overlap > 0) {
      if (!started) t0 = s.time() - 0.5 * dt;
      started = true;
      out.max_overlap = std::max(out.max_overlap, overlap);
      out.overlaps.push_back(overlap);
      out.forces.push_back(-q.force(0, 0));
    } else if (started) {
      out.contact_time = s.time() - 0.5 * dt - t0;
      break;
    }
  }
  const auto& q = s.particles();
  out.rebound_speed = q.velocity(0, 1) - q.velocity(0, 0);
  return out;
}

}  // namespace

TEST_CASE("Hertz elastic impact: force-overlap curve, peak overlap and contact time", "[physics]") {
  const double r = 1.6e-3, v = 0.5;
  const auto p = params(0.0, 1.0);
  const double y_star = effective_youngs_modulus(glass(), glass());
  const double r_eff = r / 2, m_eff = mass_of(r) / 2;
  const double t_r = rayleigh_time(glass(), r);
  const Impact im = head_on(r, v, p, 0.01 * t_r);

  // F = 4/3 Y* sqrt(R*) delta^(3/2) at every step of an undamped contact.
  REQUIRE(im.forces.size() > 50);
  for (std::size_t k = 0; k < im.forces.size(); ++k) {
    const double hertz = 4.0 / 3.0 * y_star * std::sqrt(r_eff) * std::pow(im.overlaps[k], 1.5);
    REQUIRE(im.forces[k] == Approx(hertz).epsilon(1e-9));
  }
  // Energy balance: 1/2 m* v^2 = 8/15 Y* sqrt(R*) delta_max^(5/2).
  const double delta_max = std::pow(15 * m_eff * v * v / (16 * y_star * std::sqrt(r_eff)), 0.4);
  CHECK(im.max_overlap == Approx(delta_max).epsilon(2e-3));
  // Hertz contact time t_c = 2.87 (m*^2 / (R* Y*^2 v))^(1/5).
  const double t_c = 2.87 * std::pow(m_eff * m_eff / (r_eff * y_star * y_star * v), 0.2);
  CHECK(im.contact_time == Approx(t_c).epsilon(5e-3));
  CHECK(im.rebound_speed == Approx(v).epsilon(1e-4));
}

namespace {
std::vector<double> restitution_at_speeds(double e, bool limit_force) {
  const double r = 1.5e-3;
  const double dt = 0.02 * rayleigh_time(glass(), r);
  auto p = params(0.0, e);
  p.normal.limit_force = limit_force;
  std::vector<double> measured;
  for (double v : {0.05, 0.5, 5.0}) measured.push_back(head_on(r, v, p, dt).rebound_speed / v);
  return measured;
}
}  // namespace

TEST_CASE("Coefficient of restitution is recovered and independent of impact speed (LIGGGHTS limitForce off)",
          "[physics]") {
  for (double e : {0.3, 0.5, 0.7, 0.9, 0.95}) {
    const auto measured = restitution_at_speeds(e, false);
    INFO("e = " << e << ": measured " << measured[0] << " " << measured[1] << " " << measured[2]);
    for (double m : measured) CHECK(m == Approx(e).margin(3e-3));
    // Speed independence: Hertz with this damping has no speed scale.
    CHECK(measured[0] == Approx(measured[2]).margin(3e-3));
  }
}

TEST_CASE("Restitution with the no-pull clamp: exact for elastic-ish contacts, higher for dissipative ones",
          "[physics]") {
  for (double e : {0.3, 0.5, 0.7, 0.9, 0.95}) {
    const auto measured = restitution_at_speeds(e, true);
    INFO("e = " << e << ": measured " << measured[0] << " " << measured[1] << " " << measured[2]);
    for (double m : measured) {
      CHECK(m >= e - 3e-3);  // the clamp only removes a pull, it never dissipates more
      CHECK(m == Approx(e).margin(e >= 0.9 ? 0.01 : e >= 0.7 ? 0.03 : 0.12));
    }
    CHECK(measured[0] == Approx(measured[2]).margin(3e-3));
  }
}

TEST_CASE("dem.stiffness_scale softens contacts as Hertz says and keeps the restitution", "[physics]") {
  // Scaling Y by s: the time step grows by 1/sqrt(s) (Rayleigh time), the contact time by s^-2/5 and
  // the peak overlap by s^-2/5 (Hertz), and the rebound speed does not change.
  DemParameters plain, soft;
  soft.stiffness_scale = 0.1;
  const double r = 1.5e-3, v = 0.5, e = 0.8;
  CHECK(dem_time_step(soft, glass(), r) / dem_time_step(plain, glass(), r) == Approx(1 / std::sqrt(0.1)).epsilon(1e-12));
  CHECK(dem_material(glass(), soft).youngs_modulus == Approx(0.1 * glass().youngs_modulus).epsilon(1e-15));
  CHECK(dem_material(glass(), soft).poisson_ratio == glass().poisson_ratio);
  auto impact = [&](const DemParameters& d) {
    const Material m = dem_material(glass(), d);
    return head_on(r, v, hertz_history_params(m, m, law(0.0, e)), 0.01 * rayleigh_time(m, r));
  };
  const Impact a = impact(plain), b = impact(soft);
  CHECK(b.contact_time / a.contact_time == Approx(std::pow(0.1, -0.4)).epsilon(5e-3));
  CHECK(b.max_overlap / a.max_overlap == Approx(std::pow(0.1, -0.4)).epsilon(5e-3));
  // The damped Hertz law is scale-free in Y: the rebound is the same (about e, 1 % above it here).
  CHECK(b.rebound_speed / v == Approx(a.rebound_speed / v).epsilon(1e-3));
  CHECK(a.rebound_speed / v == Approx(e).epsilon(0.02));
}
