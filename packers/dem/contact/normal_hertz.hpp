#pragma once
// Hertz normal spring with the viscous damping of LIGGGHTS 3.8 `model hertz` (Tsuji-style damping
// tuned so that a binary impact gives the coefficient of restitution e, beta = ln e / sqrt(ln^2 e + pi^2)).
#include <cmath>

#include "packers/dem/contact/contact_geometry.hpp"

namespace packbed::dem {

// 2 sqrt(5/6), the factor in front of beta sqrt(S m*) in the damping coefficients.
inline constexpr double kTwoSqrtFiveSixths = 1.8257418583505537;

struct NormalHertz {
  struct Params {
    double youngs_star = 0.0;  // Y* [Pa]
    double beta = 0.0;         // ln e / sqrt(ln^2 e + pi^2), <= 0
    // LIGGGHTS `limitForce`: clamp F_n at zero so the damping never pulls. packbed's default is on.
    bool limit_force = true;
  };

  struct Result {
    double force = 0.0;    // magnitude along the normal (>= 0 with limit_force, see below)
    double sqrt_rd = 0.0;  // sqrt(R* delta), shared with the tangential law
    double sqrt_sqrt_rd_m = 0.0;  // sqrt(sqrt(R* delta) m*), shared with the tangential damping
  };

  // v_n: relative normal velocity (v_i - v_j) . n, negative while approaching.
  // k_n = 4/3 Y* sqrt(R* delta), S_n = 2 Y* sqrt(R* delta), gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*).
  // LIGGGHTS leaves `limitForce off` by default, so its damping may pull at the end of a rebound;
  // packbed clamps F_n at zero by default because spheres in a packing are not glued together and a
  // pulling contact would hold spheres together and feed the Coulomb limit mu |F_n| with a pull.
  // Cost of the choice: with the clamp the contact ends early and the effective restitution is higher
  // than e for very dissipative contacts (e = 0.3 -> 0.40, 0.5 -> 0.55, 0.7 -> 0.72, >= 0.9 within
  // 0.01; tests/dem/test_hertz_impact.cpp); without it, e is recovered exactly. Nothing changes at rest.
  PACKBED_DEM_INLINE static Result evaluate(const Params& p, const ContactGeometry& g, double v_n) {
    Result r;
    r.sqrt_rd = std::sqrt(g.r_eff * g.overlap);
    r.sqrt_sqrt_rd_m = std::sqrt(r.sqrt_rd * g.m_eff);
    const double k_n = (4.0 / 3.0) * p.youngs_star * r.sqrt_rd;
    // sqrt(S_n m*) = sqrt(2 Y*) sqrt(sqrt(R* delta) m*)
    const double gamma_n = -kTwoSqrtFiveSixths * p.beta * std::sqrt(2.0 * p.youngs_star) * r.sqrt_sqrt_rd_m;
    r.force = k_n * g.overlap - gamma_n * v_n;
    if (p.limit_force && r.force < 0.0) r.force = 0.0;
    return r;
  }
};

}  // namespace packbed::dem
