#pragma once
// Effective material constants of a contact between two materials (docs/design.md, "Contact law"):
// 1/Y* = (1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j, 1/G* = 2(2-nu_i)(1+nu_i)/Y_i + 2(2-nu_j)(1+nu_j)/Y_j,
// beta = ln e / sqrt(ln^2 e + pi^2).
#include "core/scene.hpp"
#include "packers/dem/contact/contact_model.hpp"

namespace packbed::dem {

double effective_youngs_modulus(const Material& a, const Material& b);
double effective_shear_modulus(const Material& a, const Material& b);
// e in (0, 1]; e = 1 gives beta = 0 (no damping).
double damping_beta(double restitution);

HertzHistory::Params hertz_history_params(const Material& a, const Material& b, const ContactLaw& law);

}  // namespace packbed::dem
