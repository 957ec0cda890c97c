#pragma once
// Small builders shared by the DEM tests: materials, effective constants, a stepper without walls.
#include <cmath>
#include <functional>

#include "core/scene.hpp"
#include "packers/dem/dem_plan.hpp"  // rayleigh_time
#include "packers/resolve/scene_resolution.hpp"  // resolve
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

// 20 mm cylinder, one volume-less tube at r = 5 mm (15 mm high), one 1 mm thick plate from the tube
// to the outer wall, 2 mm glass spheres. Resolved as every run is (slab, skin, time step).
// `change` edits the raw scene before it is resolved, so the slab, skin and time step follow the
// edited geometry and materials as in a real run.
inline Scene small_pour_scene(DemParameters::Pouring pouring, int count,
                              const std::function<void(Scene&)>& change = {}) {
  Scene s;
  s.name = "dem_small";
  s.container.diameter = 0.020;
  s.container.height = 0.06;
  s.inserts.count = 1;
  s.inserts.thickness = 0.0;
  s.inserts.height = 0.015;
  s.inserts.radii = {0.005};
  s.plates.count = 1;
  s.plates.thickness = 1e-3;
  s.plates.inner_radius = 0.005;
  s.plates.height = 0.015;
  s.plates.angles = {0.3};
  s.sizes.classes = {{2e-3, 1.0}};
  s.amount.count = count;
  s.particle_material = Material{"glass", 1e8, 0.23, 2500};
  s.wall_material = s.particle_material;
  s.dem.pouring = pouring;
  s.dem.insertion_rate = 4000;
  s.dem.max_time = 0.6;
  s.seed = 42;
  if (change) change(s);
  return resolve(s);
}

}  // namespace packbed::dem::test
