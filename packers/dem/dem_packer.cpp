#include "packers/dem/dem_packer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/rng.hpp"
#include "core/scene_resolve.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/contact_material.hpp"
#include "packers/pour/insertion.hpp"
#include "packers/dem/stepper.hpp"

namespace packbed {
namespace {

using dem::HertzHistory;
using dem::Stepper;

constexpr int kAttempts = 1000;

std::string fmt(double v) { return number_text(v, 4); }

void check_inputs(const Scene& scene, const std::vector<double>& radii, int threads) {
  const DemParameters& d = scene.dem;
  if (radii.empty()) throw InputError("particles", "the DEM packer got an empty pool of radii");
  for (double r : radii)
    if (!(r > 0) || !std::isfinite(r)) throw InputError("particles", "radius " + fmt(r) + " m is not positive");
  if (threads < 1) throw InputError("threads", "must be at least 1");
  if (!(d.skin > 0)) throw InputError("dem.skin", "must be positive (resolve sets 0.25 x the smallest diameter)");
  if (d.dt < 0) throw InputError("dem.dt", "must be >= 0 (0 = from the Rayleigh time)");
  if (d.dt == 0 && !(d.rayleigh_fraction > 0)) throw InputError("dem.rayleigh_fraction", "must be > 0");
  if (d.pouring == DemParameters::Pouring::rain && !(d.insertion_rate > 0))
    throw InputError("dem.insertion_rate", "must be > 0 for rain pouring");
  if (!(d.max_time > 0)) throw InputError("dem.max_time", "must be > 0");
  if (d.insertion_z_max != 0 && d.insertion_z_max <= d.insertion_z_min)
    throw InputError("dem.insertion_z_max", "must be above dem.insertion_z_min");
  if (!(scene.particle_particle.restitution > 0 && scene.particle_particle.restitution <= 1))
    throw InputError("contact.particle_particle.restitution", "must lie in (0, 1]");
  if (!(scene.particle_wall.restitution > 0 && scene.particle_wall.restitution <= 1))
    throw InputError("contact.particle_wall.restitution", "must lie in (0, 1]");
}

// dt from the scene (explicit, or a fraction of the Rayleigh time of the smallest sphere), with the
// under-resolution warning.
void choose_time_step(const Scene& scene, double r_min, DemStats& st) {
  const DemParameters& prm = scene.dem;
  st.rayleigh_time_s = rayleigh_time(scene.particle_material, r_min);
  st.dt_s = dem_time_step(prm, scene.particle_material, r_min);
  if (st.dt_s > kMaxRayleighFraction * st.rayleigh_time_s)
    st.warnings.push_back("dt = " + fmt(st.dt_s) + " s is " + fmt(st.dt_s / st.rayleigh_time_s) +
                          " of the Rayleigh time (above " + fmt(kMaxRayleighFraction) + ": contacts may be under-resolved)");
}

dem::StepperSettings stepper_settings(const Scene& scene, double dt, double top_z, int threads) {
  const DemParameters& prm = scene.dem;
  dem::StepperSettings settings;
  settings.dt = dt;
  settings.gravity = Vec3(0, 0, -prm.gravity);
  settings.skin = prm.skin;  // resolved: 0.25 x the smallest diameter unless the scene gives one
  settings.threads = threads;
  settings.sort_spatially = true;
  // Nothing should move faster than a fall from the highest sphere (plus the release speed).
  const double fall_speed = std::sqrt(prm.initial_velocity * prm.initial_velocity + 2 * prm.gravity * std::max(0.0, top_z));
  settings.speed_limit = std::max(1.0, 4 * fall_speed);
  return settings;
}

// The stepping loop of the DEM packer: steps up to max_steps; before each step `before_step(s)` may
// insert spheres and returns whether insertion is complete; once it is, the bed counts as settled when
// the kinetic energy per sphere and the largest speed stay below the scene's thresholds for
// dem.settle_hold_time. Progress is reported against `progress_total` [s] of physical time.
template <class BeforeStep>
bool step_until_settled(Stepper<HertzHistory>& stepper, const DemParameters& prm, std::int64_t max_steps,
                        double progress_total, const Progress& progress, BeforeStep before_step) {
  const double dt = stepper.settings().dt;
  const std::int64_t check_steps = std::max<std::int64_t>(1, std::llround(prm.settle_hold_time / dt / 20));
  const std::int64_t progress_steps = 1000;
  double hold_start = -1.0;
  for (std::int64_t s = 0; s < max_steps; ++s) {
    const bool insertion_done = before_step(s);
    stepper.step();
    if (insertion_done && (s + 1) % check_steps == 0) {
      const double ke = stepper.kinetic_energy() / std::max(1, stepper.size());
      const double vmax = stepper.max_speed();
      if (ke < prm.settle_kinetic_energy && vmax < prm.settle_max_velocity) {
        if (hold_start < 0) hold_start = stepper.time();
        if (stepper.time() - hold_start >= prm.settle_hold_time - 0.5 * dt) return true;
      } else {
        hold_start = -1.0;
      }
    }
    if (progress && (s + 1) % progress_steps == 0)
      progress(std::llround(stepper.time() * 1e6), std::llround(progress_total * 1e6));
  }
  return false;
}

// Guard warnings, final packing and the statistics every DEM run reports.
void finish(Stepper<HertzHistory>& stepper, std::chrono::steady_clock::time_point wall_clock_start,
            DemResult& result) {
  DemStats& st = result.stats;
  const dem::StepperSettings& settings = stepper.settings();
  if (stepper.capped_contacts() > 0)
    st.warnings.push_back("overlap capped at " + fmt(settings.overlap_cap) + " R* in " +
                          std::to_string(stepper.capped_contacts()) + " contact-steps (largest overlap " +
                          fmt(stepper.max_overlap_rel()) + " of the diameter)");
  if (stepper.speed_limited() > 0)
    st.warnings.push_back("speed clamped to " + fmt(settings.speed_limit) + " m/s in " +
                          std::to_string(stepper.speed_limited()) + " sphere-steps");

  stepper.compute_forces();  // final overlaps
  const auto& p = stepper.particles();
  // In insertion order (the stepper keeps its slots in cell order).
  result.packing.centres.resize(3, p.count);
  result.packing.radii.resize(p.count);
  for (int s = 0; s < p.count; ++s) {
    result.packing.centres.col(stepper.ids()[s]) = p.position.col(s);
    result.packing.radii[stepper.ids()[s]] = p.radius[s];
  }
  st.inserted = p.count;
  st.steps = stepper.steps();
  st.physical_time_s = stepper.time();
  st.max_overlap_rel = stepper.max_overlap_rel();
  st.final_max_overlap_rel = stepper.current_max_overlap_rel();
  st.final_kinetic_energy = stepper.kinetic_energy();
  st.threads_used = stepper.largest_team();
  st.pack_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_clock_start).count();
  st.per_particle_step_s = stepper.particle_steps() > 0 ? st.pack_s / stepper.particle_steps() : 0.0;
}

}  // namespace

DemResult dem_pack(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress) {
  const auto wall_clock_start = std::chrono::steady_clock::now();
  check_inputs(scene, radii, threads);
  const DemParameters& prm = scene.dem;
  DemResult result;
  DemStats& st = result.stats;
  st.requested = static_cast<std::int64_t>(radii.size());

  const WallSet walls = build_walls(scene);
  const double r_min = *std::min_element(radii.begin(), radii.end());
  const double r_max = *std::max_element(radii.begin(), radii.end());

  choose_time_step(scene, r_min, st);

  // Insertion slab.
  const bool rain = prm.pouring == DemParameters::Pouring::rain;
  const bool auto_slab = prm.insertion_z_max == 0;  // a cloud sized here (a rain slab comes resolved)
  pour::InsertionSlab slab = pour::insertion_slab(scene, radii);

  // Stepper.
  const dem::StepperSettings settings = stepper_settings(scene, st.dt_s, slab.z_max, threads);
  const auto pp = dem::hertz_history_params(scene.particle_material, scene.particle_material, scene.particle_particle);
  const auto pw = dem::hertz_history_params(scene.particle_material, scene.wall_material, scene.particle_wall);
  Stepper<HertzHistory> stepper(walls, pp, pw, settings, static_cast<int>(radii.size()));
  const double density = scene.particle_material.density;
  Rng rng(scene.seed ^ 0x9e3779b97f4a7c15ULL);

  std::size_t next = 0;  // next radius of the pool to insert
  auto insert = [&](std::size_t count) {
    const auto& p = stepper.particles();
    const auto placed = pour::place_spheres(walls, p.position, p.radius, p.count, radii, next, count, slab, rng, kAttempts);
    for (const Vec3& c : placed) stepper.add(c, Vec3(0, 0, -prm.initial_velocity), radii[next++], density);
  };

  // Rain: a batch every time a sphere released at the top of the slab has fallen through it.
  const double batch_time = pour::rain_batch_time(prm, slab);
  const std::int64_t batch_steps = std::max<std::int64_t>(1, std::llround(batch_time / st.dt_s));
  std::int64_t batches = 0;
  if (!rain) {
    insert(radii.size());
    // An automatic cloud slab grows upwards until the pool fits (walls take room the estimate ignores).
    const double growth = std::max(4 * r_max, 0.25 * (slab.z_max - slab.z_min));
    pour::InsertionSlab full = slab;
    for (int grow = 0; auto_slab && grow < 40 && next < radii.size(); ++grow) {
      slab = {full.z_max, full.z_max + growth};
      full.z_max = slab.z_max;
      insert(radii.size() - next);
    }
    slab = full;
    if (next < radii.size())
      st.warnings.push_back("cloud insertion placed " + std::to_string(next) + " of " + std::to_string(radii.size()) +
                            " spheres in the slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) +
                            " m (too small for the pool); the rest were not inserted");
  }
  if (auto_slab)
    st.warnings.push_back("assumed: insertion slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) +
                          " m (cloud at packing fraction <= " + fmt(pour::kCloudPackingFraction) + ")");
  st.insertion_z_min = slab.z_min;
  st.insertion_z_max = slab.z_max;
  if (slab.z_max > walls.height)
    st.warnings.push_back("insertion slab reaches z = " + fmt(slab.z_max) + " m, above the container height " +
                          fmt(walls.height) + " m (the outer wall is continued upwards)");
  bool insertion_done = !rain;

  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(prm.max_time / st.dt_s));
  st.settled = step_until_settled(stepper, prm, max_steps, prm.max_time, progress, [&](std::int64_t s) {
    if (!insertion_done && s % batch_steps == 0) {
      const std::size_t want = pour::rain_count_due(prm, batches, batch_steps, st.dt_s, radii.size());
      if (want > next) insert(want - next);
      ++batches;
      insertion_done = next == radii.size();
    }
    return insertion_done;
  });

  if (next < radii.size() && rain)
    st.warnings.push_back("rain insertion placed " + std::to_string(next) + " of " + std::to_string(radii.size()) +
                          " spheres before the time limit (rate " + fmt(prm.insertion_rate) + " /s, slab z = " +
                          fmt(slab.z_min) + " .. " + fmt(slab.z_max) + " m)");
  if (!st.settled)
    st.warnings.push_back("not settled within dem.max_time = " + fmt(prm.max_time) + " s (kinetic energy per sphere " +
                          fmt(stepper.kinetic_energy() / std::max(1, stepper.size())) + " J, max speed " +
                          fmt(stepper.max_speed()) + " m/s)");
  finish(stepper, wall_clock_start, result);
  if (progress) progress(std::llround(prm.max_time * 1e6), std::llround(prm.max_time * 1e6));
  return result;
}

}  // namespace packbed
