#pragma once
// Mindlin tangential spring with history and a Coulomb cap, as LIGGGHTS 3.8 `tangential history`:
// the spring displacement xi accumulates the relative surface velocity, is projected onto the current
// tangent plane every step, F_t = -k_t xi; when |F_t| > mu F_n the force is scaled onto the cone, the
// displacement is reset to xi = -F_t / k_t, and no tangential damping is added in that step.
// While sticking, the damping -gamma_t v_t is added after the cone test and is not capped (LIGGGHTS
// does the same), so |F_t| may exceed mu F_n briefly when a contact is born with a large slip speed.
#include <cmath>

#include "packers/dem/contact/contact_geometry.hpp"
#include "packers/dem/contact/normal_hertz.hpp"

namespace packbed::dem {

struct TangentialHistory {
  struct Params {
    double shear_star = 0.0;  // G* [Pa]
    double beta = 0.0;        // same damping ratio as the normal law
    double friction = 0.0;    // Coulomb mu
  };
  using History = Vec3;  // spring displacement xi [m]

  // v_t: relative tangential velocity of the surfaces at the contact point.
  // k_t = S_t = 8 G* sqrt(R* delta), gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*).
  PACKBED_DEM_INLINE static Vec3 evaluate(const Params& p, const ContactGeometry& g, const NormalHertz::Result& nr,
                       const Vec3& v_t, History& xi, double dt) {
    xi += v_t * dt;
    xi -= xi.dot(g.normal) * g.normal;
    const double k_t = 8.0 * p.shear_star * nr.sqrt_rd;
    Vec3 f_t = -k_t * xi;
    const double limit = p.friction * nr.force;
    const double f_spring2 = f_t.squaredNorm();
    if (f_spring2 > limit * limit) {
      // Sliding: on the Coulomb cone, spring shortened to match, no damping this step.
      if (f_spring2 > 0.0) {
        f_t *= limit / std::sqrt(f_spring2);
        xi = -f_t / k_t;
      } else {
        f_t.setZero();
      }
    } else {
      const double gamma_t = -kTwoSqrtFiveSixths * p.beta * std::sqrt(8.0 * p.shear_star) * nr.sqrt_sqrt_rd_m;
      f_t -= gamma_t * v_t;
    }
    return f_t;
  }
};

}  // namespace packbed::dem
