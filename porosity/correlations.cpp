#include "porosity/correlations.hpp"

#include <cmath>

namespace packbed::porosity {

double jeschar_porosity(double D_over_d) { return 0.375 + 0.34 / D_over_d; }

double sonntag_porosity(double D_over_d, double eps_inf) {
  return eps_inf + 0.526 * (1 - eps_inf) / D_over_d;
}

double de_klerk_porosity(double D_over_d, double eps_inf) {
  return eps_inf + 0.35 * std::exp(-0.39 * D_over_d);
}

double kozeny_carman_permeability(double d, double eps) {
  return d * d * eps * eps * eps / (180 * (1 - eps) * (1 - eps));
}

double mehta_hawley_factor(double d, double D, double eps) { return 1 + 2 * d / (3 * D * (1 - eps)); }

double wall_corrected_permeability(double d, double D, double eps) {
  const double M = mehta_hawley_factor(d, D, eps);
  return kozeny_carman_permeability(d, eps) / (M * M);
}

}  // namespace packbed::porosity
