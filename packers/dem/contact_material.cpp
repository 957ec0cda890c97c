#include "packers/dem/contact_material.hpp"

#include <cmath>

namespace packbed::dem {

double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.youngs_modulus +
                2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.youngs_modulus);
}

double damping_beta(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

HertzHistory::Params hertz_history_params(const Material& a, const Material& b, const ContactLaw& law) {
  HertzHistory::Params p;
  p.normal.youngs_star = effective_youngs_modulus(a, b);
  p.normal.beta = damping_beta(law.restitution);
  p.tangential.shear_star = effective_shear_modulus(a, b);
  p.tangential.beta = p.normal.beta;
  p.tangential.friction = law.friction;
  return p;
}

}  // namespace packbed::dem
