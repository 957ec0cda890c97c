#include "packers/rigid/rigid_packer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/rng.hpp"
#include "core/wall_clock.hpp"
#include "geometry/point_bins.hpp"
#include "geometry/wall_set.hpp"
#include "packers/pour/insertion.hpp"
#include "packers/rigid/rigid_plan.hpp"
#include "packers/rigid/rigid_world.hpp"

namespace packbed {
namespace {

constexpr int kAttempts = 1000;
// The final projection: overlaps below this fraction of the radius are left (as in a drop bed).
constexpr double kFinalOverlapRel = 1e-9;
constexpr int kFinalSweeps = 5000;

std::string fmt(double v) { return number_text(v, 4); }

// The numerical settings of the pour: the scene's where it gives them, else derived from the
// sphere sizes and the fastest fall the pour can produce (each reported as assumed).
rigid::WorldSettings world_settings(const Scene& scene, double r_min, double r_max, double mean_radius, double top_z,
                                    int threads, RigidStats& st) {
  const RigidParameters& prm = scene.rigid;
  const double g = scene.dem.gravity, v0 = scene.dem.initial_velocity;
  rigid::WorldSettings w;
  w.gravity = Vec3(0, 0, -g);
  // The fastest sphere is one that fell from the top of the slab to the floor.
  const double fall_speed = std::max(std::sqrt(v0 * v0 + 2 * g * std::max(top_z, 0.0)), std::sqrt(g * r_min));
  // Unless the scene fixes the step, each step lets all but a thousandth of the awake spheres move
  // step_fraction of the smallest radius (rigid_world.cpp, step_length): the step at the fall speed
  // while the rain lands, up to twice that as the bed slows (the bounce threshold below holds for
  // twice the step; rigid_world.hpp).
  w.dt = prm.dt > 0 ? prm.dt : prm.step_fraction * r_min / fall_speed;
  if (prm.dt == 0) {
    w.dt_max = 2 * w.dt;
    w.step_distance = prm.step_fraction * r_min;
    st.warnings.push_back("assumed: rigid steps of " + fmt(w.dt) + " .. " + fmt(w.dt_max) + " s (" +
                          fmt(prm.step_fraction) + " of the smallest radius at the speed all but a thousandth of the awake spheres keep below; " +
                          "the shortest at the fall speed " + fmt(fall_speed) + " m/s)");
  }
  w.threads = threads;
  w.max_sweeps = prm.max_sweeps;
  w.sweeps_per_layer = prm.sweeps_per_layer;
  w.layer_height = 2 * mean_radius;
  w.sweep_tolerance = prm.sweep_tolerance;
  w.friction_pp = scene.particle_particle.friction;
  w.friction_pw = scene.particle_wall.friction;
  w.restitution_pp = scene.particle_particle.restitution;
  w.restitution_pw = scene.particle_wall.restitution;
  w.bounce_threshold = 4 * g * w.dt;
  w.sleeping = prm.sleeping;
  // Speed scale of a sphere rolling off a seat: sqrt(g d).
  w.sleep_speed = prm.sleep_speed > 0 ? prm.sleep_speed : 0.01 * std::sqrt(g * 2 * r_min);
  // The time to fall half the largest diameter from rest, sqrt(d_max / g). Twice that took 1.2
  // times as long for a bed 0.0003 denser on average (bench/README.md "rigid").
  w.sleep_time = prm.sleep_time > 0 ? prm.sleep_time : std::sqrt(2 * r_max / g);
  w.wake_speed = prm.wake_speed > 0 ? prm.wake_speed : 10 * w.sleep_speed;
  if (prm.sleeping && (prm.sleep_speed == 0 || prm.sleep_time == 0 || prm.wake_speed == 0))
    st.warnings.push_back("assumed: rigid sleeping below " + fmt(w.sleep_speed) + " m/s for " + fmt(w.sleep_time) +
                          " s, woken by spheres faster than " + fmt(w.wake_speed) + " m/s");
  st.dt_s = w.dt;
  st.sleep_speed = w.sleep_speed;
  st.sleep_time = w.sleep_time;
  st.wake_speed = w.wake_speed;
  st.bounce_threshold = w.bounce_threshold;
  return w;
}

void check_inputs(const Scene& scene, const std::vector<double>& radii, int threads) {
  if (radii.empty()) throw InputError("particles", "the rigid packer got an empty pool of radii");
  for (double r : radii)
    if (!(r > 0) || !std::isfinite(r)) throw InputError("particles", "radius " + fmt(r) + " m is not positive");
  if (threads < 1) throw InputError("threads", "must be at least 1");
  if (scene.dem.pouring == DemParameters::Pouring::rain && !(scene.dem.insertion_rate > 0))
    throw InputError("dem.insertion_rate", "must be > 0 for rain pouring");
  if (!(scene.dem.gravity > 0)) throw InputError("dem.gravity", "the rigid pour needs gravity > 0");
  check_rigid_parameters(scene);
}

void collect(rigid::World& world, RigidResult& result) {
  RigidStats& st = result.stats;
  const rigid::WorldCounters& c = world.counters();
  const int n = world.size();
  st.inserted = n;
  st.steps = c.steps;
  st.physical_time_s = world.time();
  st.longest_dt_s = c.longest_dt;
  st.mean_sweeps_per_step = c.steps > 0 ? double(c.sweeps) / double(c.steps) : 0.0;
  st.unconverged_steps = c.unconverged_steps;
  st.largest_sweep_limit = c.largest_sweep_limit;
  st.mean_awake_fraction = c.steps > 0 && n > 0 ? double(c.awake_sphere_steps) / double(c.steps) / n : 0.0;
  st.mean_contacts_per_step = c.steps > 0 ? double(c.contact_steps) / double(c.steps) : 0.0;
  st.mean_solves_per_contact = c.contact_steps > 0 ? double(c.contact_solves) / double(c.contact_steps) : 0.0;
  st.threads_used = world.settings().threads;
  st.neighbour_list_builds = c.list_builds;
  st.list_walk_fraction = c.awake_sphere_steps > 0 ? double(c.list_walks) / double(c.awake_sphere_steps) : 0.0;
  st.sleeps = c.sleeps;
  st.wakes = c.wakes;
  st.asleep_at_end = n - world.awake_count();
  st.final_kinetic_energy = world.kinetic_energy();
  st.max_overlap_rel_run = world.max_overlap_rel();
  st.final_max_overlap_rel = world.remove_overlaps(kFinalOverlapRel, kFinalSweeps);
  st.final_projection_sweeps = c.final_sweeps;
  if (st.final_max_overlap_rel > kFinalOverlapRel)
    st.warnings.push_back("overlaps left after the final projection: largest " + fmt(st.final_max_overlap_rel) +
                          " of the radius (above " + fmt(kFinalOverlapRel) + ")");
  result.packing.centres.resize(3, n);
  result.packing.radii.resize(n);
  for (int i = 0; i < n; ++i) {
    result.packing.centres.col(i) = world.position(i);
    result.packing.radii[i] = world.radius(i);
  }
}

}  // namespace

RigidResult rigid_pack(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress) {
  const auto wall_clock_start = std::chrono::steady_clock::now();
  check_inputs(scene, radii, threads);
  const DemParameters& pour = scene.dem;
  const RigidParameters& prm = scene.rigid;
  RigidResult result;
  RigidStats& st = result.stats;
  st.requested = static_cast<std::int64_t>(radii.size());

  const WallSet walls = build_walls(scene);
  const double r_min = *std::min_element(radii.begin(), radii.end());
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const bool rain = pour.pouring == DemParameters::Pouring::rain;
  // A resolved rain scene carries its slab; a cloud's is sized for the pool, as the DEM pour does.
  pour::InsertionSlab slab = pour::insertion_slab(scene, radii);
  const double mean_radius = std::accumulate(radii.begin(), radii.end(), 0.0) / static_cast<double>(radii.size());
  rigid::World world(walls, world_settings(scene, r_min, r_max, mean_radius, slab.z_max, threads, st));
  const double dt = world.settings().dt;
  Rng rng(scene.seed ^ 0x9e3779b97f4a7c15ULL);

  std::size_t next = 0;
  Eigen::Matrix3Xd centres;
  Eigen::VectorXd placed_radii;
  auto insert = [&](std::size_t count) {
    const int n = world.size();
    centres.resize(3, n);
    placed_radii.resize(n);
    for (int i = 0; i < n; ++i) {
      centres.col(i) = world.position(i);
      placed_radii[i] = world.radius(i);
    }
    const std::vector<Vec3> placed = pour::place_spheres(walls, centres, placed_radii, n, radii, next, count, slab, rng, kAttempts);
    // The batch joins the world in cell order, each sphere with its own radius: a batch is placed
    // at random across the slab, and spheres that touch should lie near each other in memory (at
    // 10^6 spheres a batch no longer fits in cache).
    Eigen::Matrix3Xd batch(3, placed.size());
    for (std::size_t k = 0; k < placed.size(); ++k) batch.col(k) = placed[k];
    for (const std::int32_t k : cell_order(batch, static_cast<int>(placed.size()), 2 * r_max))
      world.add(placed[k], Vec3(0, 0, -pour.initial_velocity), radii[next + k], scene.particle_material.density);
    next += placed.size();
  };

  // Batches enter every batch_steps shortest steps (the step a fixed-step pour takes), at the first
  // step that starts at or after that time: at most one step late when steps are longer.
  const double batch_time = pour::rain_batch_time(pour, slab);
  const std::int64_t batch_steps = std::max<std::int64_t>(1, std::llround(batch_time / dt));
  const double batch_period = static_cast<double>(batch_steps) * dt, time_slack = 1e-6 * dt;
  std::int64_t batches = 0;
  if (!rain) insert(radii.size());
  if (!rain && next < radii.size())
    st.warnings.push_back("cloud insertion placed " + std::to_string(next) + " of " + std::to_string(radii.size()) +
                          " spheres in the slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) + " m");
  bool insertion_done = !rain;
  // The pour has settled when every sphere sleeps, or when for sleep_time no awake sphere has been
  // fast enough to wake another (wake_speed), leaving aside spheres awake for more than ten sleep
  // times as long as they are no more than settle_awake_fraction of the bed (at least one): those
  // are rattlers in their cages and rollers (without rolling resistance a sphere on a flat floor or
  // along a wall rolls on for seconds), which cannot change the sleeping bed. They are counted in
  // the report.
  const double settle_speed = world.settings().wake_speed;
  const double long_awake = 10 * st.sleep_time;
  const int rollers_allowed = std::max<int>(1, static_cast<int>(prm.settle_awake_fraction * radii.size()));
  double quiet_since = -1.0, few_awake_since = -1.0;
  for (std::int64_t s = 0; world.time() < prm.max_time - time_slack; ++s) {
    if (!insertion_done && world.time() >= static_cast<double>(batches) * batch_period - time_slack) {
      const std::size_t want = pour::rain_count_due(pour, batches, batch_steps, dt, radii.size());
      if (want > next) insert(want - next);
      ++batches;
      insertion_done = next == radii.size();
    }
    world.step();
    if (insertion_done) {
      if (world.awake_count() == 0) {
        st.settled = true;
        break;
      }
      // A handful of spheres that keep waking each other (bouncers in a corner of floor and wall)
      // cannot change the sleeping bed either: at most rollers_allowed awake for ten sleep times.
      if (world.awake_count() <= rollers_allowed) {
        if (few_awake_since < 0) few_awake_since = world.time();
        if (world.time() - few_awake_since >= long_awake) {
          st.settled = true;
          break;
        }
      } else {
        few_awake_since = -1.0;
      }
      const rigid::World::Motion m = world.motion(settle_speed, long_awake);
      if (m.fast == 0 && m.long_awake <= rollers_allowed) {
        if (quiet_since < 0) quiet_since = world.time();
        if (world.time() - quiet_since >= st.sleep_time) {
          st.settled = true;
          break;
        }
      } else {
        quiet_since = -1.0;
      }
    }
    if (progress && (s + 1) % 200 == 0)
      progress(std::llround(world.time() * 1e6), std::llround(prm.max_time * 1e6));
  }
  if (next < radii.size())
    st.warnings.push_back("insertion placed " + std::to_string(next) + " of " + std::to_string(radii.size()) +
                          " spheres (slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) + " m)");
  if (!st.settled)
    st.warnings.push_back("not settled within rigid.max_time = " + fmt(prm.max_time) + " s (" +
                          std::to_string(world.awake_count()) + " spheres still awake, largest speed " +
                          fmt(world.max_speed()) + " m/s, sweeps limited to " +
                          std::to_string(world.counters().largest_sweep_limit) +
                          " per step); a bed that keeps waking may need more rigid.sweeps_per_layer (now " +
                          fmt(prm.sweeps_per_layer) + ") or rigid.max_sweeps (now " + std::to_string(prm.max_sweeps) +
                          ")");
  collect(world, result);
  st.pack_s = seconds_since(wall_clock_start);
  if (progress) progress(std::llround(prm.max_time * 1e6), std::llround(prm.max_time * 1e6));
  return result;
}

}  // namespace packbed
