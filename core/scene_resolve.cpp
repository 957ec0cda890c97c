#include "core/scene_resolve.hpp"

#include "core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"
#include "core/size_distribution.hpp"
#include "core/value_checks.hpp"

namespace packbed {
namespace {

std::string num(double v) { return number_text(v); }

void validate_material(const std::string& key, const Material& m) {
  require_positive(key + ".youngs_modulus", m.youngs_modulus, " Pa");
  require_positive(key + ".density", m.density, " kg/m^3");
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    throw InputError(key + ".poisson_ratio", "must lie in (-1, 0.5) (got " + num(m.poisson_ratio) + ")");
}

void resolve_sizes(const Scene& s) {
  if (s.sizes.classes.empty()) throw InputError("particles.sizes", "no particle sizes given");
  double sum = 0;
  for (std::size_t i = 0; i < s.sizes.classes.size(); ++i) {
    const std::string key = "particles.sizes[" + std::to_string(i) + "]";
    require_positive(key + ".diameter", s.sizes.classes[i].diameter);
    require_finite(key + ".fraction", s.sizes.classes[i].fraction, "");
    if (!(s.sizes.classes[i].fraction >= 0))
      throw InputError(key + ".fraction", "must not be negative (got " + num(s.sizes.classes[i].fraction) + ")");
    sum += s.sizes.classes[i].fraction;
  }
  const double d_min = min_diameter(s.sizes), D = s.container.diameter, H = s.container.height;
  if (D > kMaxContainerDiameters * d_min || H > kMaxContainerDiameters * d_min)
    throw InputError(D > kMaxContainerDiameters * d_min ? "container.diameter" : "container.height",
                     num(std::max(D, H)) + " m is more than " + num(kMaxContainerDiameters) +
                         " times the smallest particle diameter " + num(d_min) +
                         " m (the packers' grids have cells about one diameter wide)");
  if (std::abs(sum - 1) > 1e-6)
    throw InputError("particles.sizes", std::string(s.sizes.basis == SizeDistribution::Basis::mass ? "mass" : "number") +
                                            " fractions sum to " + num(sum) + ", not 1");
}

void resolve_inserts(Scene& s) {
  ConcentricInserts& in = s.inserts;
  const double D = s.container.diameter, t = in.thickness;
  if (in.count < 0) throw InputError("inserts.count", "must not be negative (got " + std::to_string(in.count) + ")");
  require_non_negative("inserts.thickness", t);
  require_non_negative("inserts.height", in.height);
  if (in.height == 0) in.height = s.container.height;
  if (in.height > s.container.height)
    throw InputError("inserts.height", num(in.height) + " m exceeds the container height " + num(s.container.height) + " m");
  if (in.count == 0) {
    in.radii.clear();
    return;
  }
  if (in.radii.empty()) {
    const double gap = insert_gap(D, in.count, t);
    if (gap <= 0)
      throw InputError("inserts.thickness", num(t) + " m leaves no gap between tubes (gap D/(2n+1) = " +
                                                num(D / (2 * in.count + 1)) + " m)");
    // Cells between volume-less or thick tubes are annuli of width `gap` (and a disk of that diameter):
    // a sphere wider than that fits nowhere. (Exact; finer cases are the cell check of
    // resolve_with_plan in geometry/scene_plan.)
    const double d_min = min_diameter(s.sizes);
    if (d_min > gap)
      throw InputError("particles.sizes", "a particle of diameter " + num(d_min) + " m fits into no cell: the gap between " +
                                              std::to_string(in.count) + " inserts is only " + num(gap) + " m");
    in.radii = equidistant_radii(D, in.count);
    return;
  }
  // Explicit radii: tubes must be ordered, clear of each other, of the axis and of the outer wall.
  if (static_cast<int>(in.radii.size()) != in.count)
    throw InputError("inserts.radii", "gives " + std::to_string(in.radii.size()) + " radii for " +
                                          std::to_string(in.count) + " inserts");
  double inner = 0;  // outer face of the previous wall (the axis first)
  for (std::size_t k = 0; k < in.radii.size(); ++k) {
    const std::string key = "inserts.radii[" + std::to_string(k) + "]";
    const double r = in.radii[k];
    if (r + t / 2 >= outer_face_radius(s))
      throw InputError(key, "tube at r = " + num(r) + " m (outer face " + num(r + t / 2) +
                                " m) is outside the container (outer wall face at r = " + num(outer_face_radius(s)) + " m)");
    if (r - t / 2 <= inner)
      throw InputError(key, "tube at r = " + num(r) + " m leaves no gap to the wall or axis inside it");
    inner = r + t / 2;
  }
}

void resolve_plates(Scene& s) {
  RadialPlates& p = s.plates;
  const double R = outer_face_radius(s), t = p.thickness;
  if (p.count < 0) throw InputError("plates.count", "must not be negative (got " + std::to_string(p.count) + ")");
  require_non_negative("plates.thickness", t);
  require_non_negative("plates.inner_radius", p.inner_radius);
  require_non_negative("plates.height", p.height);
  if (p.height == 0) p.height = s.container.height;
  if (p.height > s.container.height)
    throw InputError("plates.height", num(p.height) + " m exceeds the container height " + num(s.container.height) + " m");
  if (p.count == 0) {
    p.angles.clear();
    return;
  }
  if (p.inner_radius >= R)
    throw InputError("plates.inner_radius", num(p.inner_radius) + " m is not inside the container (radius " + num(R) + " m)");
  // Plates fit when neighbours are still apart where they are widest apart, at the outer wall: a plate
  // of thickness t covers the half-angle asin(t/2R) there, so m plates need t < 2R sin(pi/m). Near the
  // axis thick plates merge into one solid hub; that is wall, not an error.
  const double limit = p.count == 1 ? 2 * R : 2 * R * std::sin(M_PI / p.count);
  if (t >= limit)
    throw InputError("plates.count", std::to_string(p.count) + " plates " + num(t) +
                                         " m thick do not fit: they close the container at the outer wall "
                                         "(need thickness < 2R sin(pi/m) = " + num(limit) + " m)");
  // A sector's inscribed circle is narrower than its arc at the outer wall, so when that arc is below
  // the smallest diameter no sector takes a particle (this also bounds m before angles are allocated).
  const double arc = 2 * M_PI * R / p.count, d_min = min_diameter(s.sizes);
  if (p.count > 1 && arc < d_min)
    throw InputError("plates.count", std::to_string(p.count) + " plates do not fit: the sectors are " + num(arc) +
                                         " m wide at the outer wall, narrower than the smallest particle (" +
                                         num(d_min) + " m)");
  if (p.angles.empty()) {
    for (int k = 0; k < p.count; ++k) p.angles.push_back(2 * M_PI * k / p.count);
    return;
  }
  if (static_cast<int>(p.angles.size()) != p.count)
    throw InputError("plates.angles", "gives " + std::to_string(p.angles.size()) + " angles for " +
                                          std::to_string(p.count) + " plates");
  for (std::size_t k = 0; k < p.angles.size(); ++k)
    if (!(p.angles[k] >= 0 && p.angles[k] < 2 * M_PI) || (k > 0 && p.angles[k] <= p.angles[k - 1]))
      throw InputError("plates.angles[" + std::to_string(k) + "]", "angles must increase within [0, 2 pi)");
}

void resolve_amount(Scene& s) {
  ParticleAmount& a = s.amount;
  const double v_mean = mean_particle_volume(s.sizes);
  if (a.mass && a.fill_height)
    throw InputError("particles.mass", "give either particles.mass or particles.fill_height, not both");
  if (!(a.assumed_porosity >= 0 && a.assumed_porosity < 1))
    throw InputError("particles.assumed_porosity", "must lie in [0, 1) (got " + num(a.assumed_porosity) + ")");
  if (a.count && *a.count <= 0)
    throw InputError("particles.count", "must be positive (got " + std::to_string(*a.count) + ")");
  if (a.count && *a.count > kMaxParticles)
    throw InputError("particles.count", std::to_string(*a.count) + " is more than the " +
                                            std::to_string(kMaxParticles) + " particles a run can hold");
  if (a.mass) {
    require_positive("particles.mass", *a.mass, " kg");
    const double particle_mass = s.particle_material.density * v_mean;
    const double particles = std::round(*a.mass / particle_mass);
    if (particles < 1) throw InputError("particles.mass", num(*a.mass) + " kg is less than one particle");
    if (particles > static_cast<double>(kMaxParticles))
      throw InputError("particles.mass", num(*a.mass) + " kg is about " + num(particles) + " particles, more than the " +
                                             std::to_string(kMaxParticles) + " a run can hold");
    const auto from_mass = static_cast<std::int64_t>(particles);
    if (a.count && *a.count != from_mass)
      throw InputError("particles.count", std::to_string(*a.count) + " conflicts with particles.mass, which gives " +
                                              std::to_string(from_mass));
    if (!a.count)
      s.assumptions.push_back("particle count " + std::to_string(from_mass) + " from total mass " + num(*a.mass) +
                              " kg and the mean particle mass " + num(particle_mass) + " kg");
    a.count = from_mass;
  }
  // A fill height without a count becomes a count in resolve_with_plan() (geometry/scene_plan), which needs the
  // free area; so does the default count.
  if (a.fill_height) {
    require_positive("particles.fill_height", *a.fill_height);
    if (*a.fill_height > s.container.height)
      throw InputError("particles.fill_height", num(*a.fill_height) + " m exceeds the container height " +
                                                    num(s.container.height) + " m");
  }
}

}  // namespace

std::vector<double> equidistant_radii(double container_diameter, int n) {
  const double gap = container_diameter / (2 * n + 1);
  std::vector<double> radii;
  for (int k = 1; k <= n; ++k) radii.push_back((2 * k - 1) * gap / 2);
  return radii;
}

double insert_gap(double container_diameter, int n, double thickness) {
  return container_diameter / (2 * n + 1) - (n > 0 ? thickness : 0.0);
}

double outer_face_radius(const Scene& scene) {
  const double t = scene.inserts.count > 0 ? scene.inserts.thickness : 0.0;
  return scene.container.diameter / 2 - t / 2;
}

Scene resolve_values(Scene s) {
  s.assumptions.clear();
  s.warnings.clear();
  require_positive("container.diameter", s.container.diameter);
  require_positive("container.height", s.container.height);
  resolve_sizes(s);
  validate_material("materials.particle", s.particle_material);
  validate_material("materials.wall", s.wall_material);
  check_contact_law("contact.particle_particle", s.particle_particle);
  check_contact_law("contact.particle_wall", s.particle_wall);
  resolve_inserts(s);
  resolve_plates(s);
  resolve_amount(s);
  AnalysisParameters& an = s.analysis;
  require_positive("analysis.window_height", an.window_height);
  // Upper bounds that keep an analysis finite: more windows than this overlap almost entirely, more
  // Monte Carlo points take minutes per window, finer bins than this hold no statistics.
  if (an.window_count < 1 || an.window_count > kMaxWindows)
    throw InputError("analysis.window_count", "must be from 1 to " + std::to_string(kMaxWindows) + " (got " +
                                                  std::to_string(an.window_count) + ")");
  if (an.mc_points < 1 || an.mc_points > kMaxMonteCarloPoints)
    throw InputError("analysis.mc_points", "must be from 1 to " + std::to_string(kMaxMonteCarloPoints) + " (got " +
                                               std::to_string(an.mc_points) + ")");
  require_non_negative("analysis.profile_bin", an.profile_bin);
  if (an.profile_bin == 0) an.profile_bin = mean_diameter(s.sizes) / 40;
  if (an.profile_bin < min_diameter(s.sizes) / 1000)
    throw InputError("analysis.profile_bin", num(an.profile_bin) + " m is finer than a thousandth of the smallest diameter");
  return s;
}

}  // namespace packbed
