#pragma once
// Small builders shared by the DEM tests: materials, effective constants, a stepper without walls.
#include <cmath>

#include "core/scene.hpp"
#include "core/scene_resolve.hpp"  // rayleigh_time
#include "geometry/wall_set.hpp"
#include "packers/dem/contact_material.hpp"
#include "packers/dem/stepper.hpp"

namespace packbed::dem::test {

inline Material glass() {
  Material m;
  m.youngs_modulus = 1e8;
  m.poisson_ratio = 0.23;
  m.density = 2500;
  return m;
}

inline ContactLaw law(double mu, double e) {
  ContactLaw l;
  l.friction = mu;
  l.restitution = e;
  return l;
}

inline HertzHistory::Params params(double mu, double e, const Material& m = glass()) {
  return hertz_history_params(m, m, law(mu, e));
}

inline WallSet no_walls() {
  WallSet w;
  w.radius = 1.0;
  w.height = 1.0;
  return w;
}

inline WallSet floor_only() {
  WallSet w = no_walls();
  w.walls.push_back(Floor{});
  return w;
}

inline double mass_of(double r, const Material& m = glass()) { return m.density * 4.0 / 3.0 * M_PI * r * r * r; }

inline StepperSettings settings(double dt, const Vec3& g = Vec3::Zero(), double skin = 1e-4) {
  StepperSettings s;
  s.dt = dt;
  s.gravity = g;
  s.skin = skin;
  return s;
}

}  // namespace packbed::dem::test
