#include "packers/dem/dem_plan.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/size_distribution.hpp"
#include "core/value_checks.hpp"

namespace packbed {

Material dem_material(const Material& material, const DemParameters& dem) {
  Material m = material;
  m.youngs_modulus *= dem.stiffness_scale;
  return m;
}

double dem_time_step(const DemParameters& dem, const Material& particle, double r_min) {
  return dem.dt > 0 ? dem.dt : dem.rayleigh_fraction * rayleigh_time(dem_material(particle, dem), r_min);
}

double rayleigh_time(const Material& m, double radius) {
  const double shear_modulus = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  return M_PI * radius * std::sqrt(m.density / shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

void check_dem_parameters(const Scene& s) {
  const DemParameters& d = s.dem;
  check_contact_law("contact.particle_particle", s.particle_particle);
  check_contact_law("contact.particle_wall", s.particle_wall);
  require_non_negative("dem.dt", d.dt, " s");
  require_positive("dem.rayleigh_fraction", d.rayleigh_fraction, "");
  require_positive("dem.insertion_rate", d.insertion_rate, " 1/s");
  require_non_negative("dem.initial_velocity", d.initial_velocity, " m/s");
  require_positive("dem.settle_kinetic_energy", d.settle_kinetic_energy, " J");
  require_positive("dem.settle_max_velocity", d.settle_max_velocity, " m/s");
  require_non_negative("dem.settle_hold_time", d.settle_hold_time, " s");
  require_positive("dem.max_time", d.max_time, " s");
  require_non_negative("dem.skin", d.skin);
  require_non_negative("dem.gravity", d.gravity, " m/s^2");
  require_non_negative("dem.insertion_z_min", d.insertion_z_min);
  require_non_negative("dem.insertion_z_max", d.insertion_z_max);
  if (!(d.stiffness_scale > 0 && d.stiffness_scale <= 1))
    throw InputError("dem.stiffness_scale", "must be in (0, 1] (got " + number_text(d.stiffness_scale) + ")");
  if (!(d.settle_displacement_fraction >= 0 && d.settle_displacement_fraction < 1))
    throw InputError("dem.settle_displacement_fraction",
                     "must be in [0, 1) (got " + number_text(d.settle_displacement_fraction) + "; 0 = off)");
  require_non_negative("dem.sleep_speed", d.sleep_speed, " m/s");
  require_non_negative("dem.sleep_time", d.sleep_time, " s");
  require_non_negative("dem.wake_speed", d.wake_speed, " m/s");
  if (d.sleeping && d.sleep_time == 0 && d.settle_hold_time == 0)
    throw InputError("dem.sleep_time", "must be positive when dem.settle_hold_time is 0 (it defaults to the hold time)");
}

void check_resolved_skin(const Scene& s) {
  if (!(s.dem.skin > 0)) throw InputError("dem.skin", "must be positive (resolve sets 0.25 x the smallest diameter)");
}

namespace {

// The sleeping thresholds follow the settling rule: a sphere freezes when ten times slower than a
// settled bed may be, for as long as the bed must stay calm, and wakes at the settled bed's speed.
void resolve_dem_sleeping(Scene& s) {
  DemParameters& d = s.dem;
  std::string assumed;
  auto fill = [&](double& value, double by_default, const char* name, const char* rule) {
    if (value != 0) return;
    value = by_default;
    assumed += std::string(assumed.empty() ? "" : ", ") + "dem." + name + " = " + number_text(value) + " (" + rule + ")";
  };
  fill(d.sleep_speed, 0.1 * d.settle_max_velocity, "sleep_speed", "0.1 x settle_max_velocity");
  fill(d.sleep_time, d.settle_hold_time, "sleep_time", "settle_hold_time");
  fill(d.wake_speed, d.settle_max_velocity, "wake_speed", "settle_max_velocity");
  if (!assumed.empty()) s.assumptions.push_back({"dem sleeping: " + assumed, {"dem"}});
  s.warnings.push_back({"dem.sleeping: spheres slower than " + number_text(d.sleep_speed) + " m/s for " +
                            number_text(d.sleep_time) + " s are frozen until touched; a shortcut, check it against a "
                            "run without it",
                        {"dem"}});
}

}  // namespace

void resolve_dem(Scene& s) {
  DemParameters& d = s.dem;
  const double d_min = min_diameter(s.sizes);
  check_dem_parameters(s);
  if (d.stiffness_scale < 1)
    s.warnings.push_back({"dem.stiffness_scale = " + number_text(d.stiffness_scale) +
                              ": dem softens every contact (Young's moduli x " + number_text(d.stiffness_scale) +
                              ", time step x " + number_text(1 / std::sqrt(d.stiffness_scale)) +
                              "); a shortcut, check it against a run without it",
                          {"dem"}});

  if (d.settle_displacement_fraction > 0)
    s.warnings.push_back({"dem.settle_displacement_fraction = " + number_text(d.settle_displacement_fraction) +
                              ": dem also stops once no sphere moves " + number_text(d.settle_displacement_fraction) +
                              " of the smallest diameter in dem.settle_hold_time; a shortcut, check it against a run "
                              "without it",
                          {"dem"}});

  if (d.sleeping) resolve_dem_sleeping(s);

  const double t_rayleigh = rayleigh_time(dem_material(s.particle_material, d), d_min / 2);
  if (d.dt == 0) {
    d.dt = dem_time_step(d, s.particle_material, d_min / 2);
    s.assumptions.push_back({"dem.dt = " + number_text(d.rayleigh_fraction) +
                                 " x Rayleigh time of the smallest particle = " + number_text(d.dt) + " s",
                             {"dem"}});
  }
  if (d.max_time / d.dt > kMaxDemSteps)
    throw InputError("dem.max_time", number_text(d.max_time) + " s at dem.dt = " + number_text(d.dt) +
                                         " s is more than " + number_text(kMaxDemSteps) + " time steps");
  if (d.dt > kMaxRayleighFraction * t_rayleigh)
    s.warnings.push_back({"dem.dt = " + number_text(d.dt) + " s exceeds " + number_text(kMaxRayleighFraction) +
                              " x Rayleigh time (" + number_text(kMaxRayleighFraction * t_rayleigh) + " s)",
                          {"dem"}});
  if (d.skin == 0) d.skin = 0.25 * d_min;
}

}  // namespace packbed
