#include "packers/dem/dem_packer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/binary_state.hpp"
#include "core/rng.hpp"
#include "core/stop_request.hpp"
#include "packers/dem/dem_plan.hpp"
#include "core/wall_clock.hpp"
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
  if (radii.empty()) throw InputError("particles", "the DEM packer got an empty pool of radii");
  for (double r : radii)
    if (!(r > 0) || !std::isfinite(r)) throw InputError("particles", "radius " + fmt(r) + " m is not positive");
  if (threads < 1) throw InputError("threads", "must be at least 1");
  check_dem_parameters(scene);
  // What resolve() fills in (the skin; the rain slab is pour::insertion_slab's check).
  check_resolved_skin(scene);
}

// dt from the scene (explicit, or a fraction of the Rayleigh time of the smallest sphere). A step
// above kMaxRayleighFraction of the Rayleigh time is resolve()'s warning (the scene's, in the report).
void choose_time_step(const Scene& scene, double r_min, DemStats& st) {
  const DemParameters& prm = scene.dem;
  st.rayleigh_time_s = rayleigh_time(dem_material(scene.particle_material, prm), r_min);
  st.dt_s = dem_time_step(prm, scene.particle_material, r_min);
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
  if (prm.sleeping) {
    settings.sleep_speed = prm.sleep_speed;
    settings.sleep_steps = std::max<std::int64_t>(1, std::llround(prm.sleep_time / dt));
    settings.wake_speed = prm.wake_speed;
  }
  return settings;
}

// The pour besides the stepper: what a checkpoint saves with it.
struct PourState {
  std::int64_t step = 0;       // loop steps done
  std::size_t next = 0;        // next radius of the pool to insert
  std::int64_t batches = 0;    // rain batches started
  bool insertion_done = false;
  double hold_start = -1.0;    // [s] since when the bed has been calm; -1 = it is not
  // The motion rule (dem.settle_displacement_fraction): since when, and the positions by id then.
  double still_start = -1.0;
  Eigen::Matrix3Xd still_reference;
  std::string settled_by;  // which rule ended the pour ("kinetic energy" or "motion"); empty: neither
  pour::InsertionSlab slab;
  std::vector<std::string> warnings;  // the notes made before the loop
  double earlier_wall_s = 0.0;  // wall-clock time of the segments before a resume
  int resumes = 0;
};

constexpr const char* kCheckpointTag = "packbed dem checkpoint v4";

// Identifies the pool and the physics a checkpoint belongs to: FNV-1a over the radii, seed and time step.
std::uint64_t pool_fingerprint(const Scene& scene, const std::vector<double>& radii, double dt) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* data, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) h = (h ^ b[k]) * 1099511628211ULL;
  };
  mix(radii.data(), radii.size() * sizeof(double));
  mix(&scene.seed, sizeof scene.seed);
  mix(&dt, sizeof dt);
  return h;
}

// Written to a temporary file and renamed over the checkpoint: a stop during the write leaves the
// previous checkpoint whole.
void write_checkpoint(const std::string& path, std::uint64_t fingerprint, const Stepper<HertzHistory>& stepper,
                      const PourState& pour, const Rng& rng, double wall_s) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    StateWriter out(file);
    out.text(kCheckpointTag);
    out.value(fingerprint);
    stepper.write_state(out);
    out.value(pour.step);
    out.value(static_cast<std::uint64_t>(pour.next));
    out.value(pour.batches);
    out.value(pour.insertion_done);
    out.value(pour.hold_start);
    out.value(pour.still_start);
    out.columns(pour.still_reference, pour.still_reference.cols());
    out.value(pour.slab.z_min);
    out.value(pour.slab.z_max);
    out.value(static_cast<std::uint64_t>(pour.warnings.size()));
    for (const std::string& w : pour.warnings) out.text(w);
    out.value(wall_s);
    out.value(pour.resumes);
    std::ostringstream engine;
    engine << rng.engine();
    out.text(engine.str());
    file.flush();
    if (!out.ok() || !file) throw std::runtime_error("cannot write the checkpoint " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write the checkpoint " + path + ": " + ec.message());
}

void read_checkpoint(const std::string& path, std::uint64_t fingerprint, Stepper<HertzHistory>& stepper,
                     PourState& pour, Rng& rng) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StateFileError("cannot read the checkpoint " + path);
  StateReader in(file);
  in.expect(kCheckpointTag);
  if (in.value<std::uint64_t>() != fingerprint)
    throw StateFileError("the checkpoint " + path + " is of another pool, seed or time step");
  stepper.read_state(in);
  pour.step = in.value<std::int64_t>();
  pour.next = static_cast<std::size_t>(in.value<std::uint64_t>());
  pour.batches = in.value<std::int64_t>();
  pour.insertion_done = in.value<bool>();
  pour.hold_start = in.value<double>();
  pour.still_start = in.value<double>();
  pour.still_reference.resize(3, stepper.size());  // the window holds every sphere, or none yet
  pour.still_reference.conservativeResize(3, in.columns(pour.still_reference));
  pour.slab.z_min = in.value<double>();
  pour.slab.z_max = in.value<double>();
  pour.warnings.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  for (std::string& w : pour.warnings) w = in.text();
  pour.earlier_wall_s = in.value<double>();
  pour.resumes = in.value<int>() + 1;
  std::istringstream engine(in.text());
  engine >> rng.engine();
  if (!engine || pour.next != static_cast<std::size_t>(stepper.size()))
    throw StateFileError("the checkpoint " + path + " is corrupt");
}

// When the loop saves: every `every_s` of wall time (looked at every 1000 steps) and on a stop request.
class CheckpointClock {
 public:
  explicit CheckpointClock(const DemCheckpoints& c) : c_(c), last_(std::chrono::steady_clock::now()) {}
  bool due(std::int64_t step) {
    if (c_.path.empty() || c_.every_s <= 0 || step % 1000 != 0 || seconds_since(last_) < c_.every_s) return false;
    last_ = std::chrono::steady_clock::now();
    return true;
  }

 private:
  const DemCheckpoints& c_;
  std::chrono::steady_clock::time_point last_;
};

// The motion rule: true once no sphere has moved more than `limit` from where it was when the current
// window opened, for `hold` of time; a sphere beyond it opens a new window here.
bool stayed_still(const Stepper<HertzHistory>& stepper, double limit, double hold, PourState& pour) {
  const auto& p = stepper.particles();
  const std::vector<std::int32_t>& ids = stepper.ids();
  const int n = stepper.size();
  bool moved = pour.still_start < 0 || pour.still_reference.cols() != n;
  for (int s = 0; s < n && !moved; ++s)
    moved = (p.position.col(s) - pour.still_reference.col(ids[s])).squaredNorm() > limit * limit;
  if (moved) {
    pour.still_reference.resize(3, n);
    for (int s = 0; s < n; ++s) pour.still_reference.col(ids[s]) = p.position.col(s);
    pour.still_start = stepper.time();
    return false;
  }
  return stepper.time() - pour.still_start >= hold;
}

// The stepping loop of the DEM packer, from pour.step up to max_steps: before each step
// `before_step(s)` may insert spheres and returns whether insertion is complete; once it is, the bed
// counts as settled when the kinetic energy per sphere and the largest speed stay below the scene's
// thresholds for dem.settle_hold_time, or (still_limit > 0) when no sphere has moved more than
// still_limit [m] in that time. `save(stopping)` writes a checkpoint when one is due (between
// steps, so a resumed loop repeats nothing); after a stop request it saves and throws DemInterrupted.
// Progress is reported against `progress_total` [s] of physical time.
template <class BeforeStep, class Save>
bool step_until_settled(Stepper<HertzHistory>& stepper, const DemParameters& prm, double still_limit,
                        std::int64_t max_steps, double progress_total, const Progress& progress, PourState& pour,
                        CheckpointClock& clock, bool checkpointing, BeforeStep before_step, Save save) {
  const double dt = stepper.settings().dt;
  const std::int64_t check_steps = std::max<std::int64_t>(1, std::llround(prm.settle_hold_time / dt / 20));

  const std::int64_t progress_steps = 1000;
  for (; pour.step < max_steps; ++pour.step) {
    const std::int64_t s = pour.step;
    if (checkpointing && stop_requested()) {
      save();
      throw DemInterrupted("stopped at t = " + number_text(stepper.time(), 4) + " s of " + number_text(prm.max_time, 4) +
                               " s; a checkpoint was written",
                           stepper.time());
    }
    if (clock.due(s)) save();
    pour.insertion_done = before_step(s);
    stepper.step();
    if (pour.insertion_done && (s + 1) % check_steps == 0) {
      if (still_limit > 0 && stayed_still(stepper, still_limit, prm.settle_hold_time - 0.5 * dt, pour)) {
        ++pour.step;
        pour.settled_by = "motion";
        return true;
      }
      const double ke = stepper.kinetic_energy() / std::max(1, stepper.size());
      const double vmax = stepper.max_speed();
      if (ke < prm.settle_kinetic_energy && vmax < prm.settle_max_velocity) {
        if (pour.hold_start < 0) pour.hold_start = stepper.time();
        if (stepper.time() - pour.hold_start >= prm.settle_hold_time - 0.5 * dt) {
          ++pour.step;
          pour.settled_by = "kinetic energy";
          return true;
        }
      } else {
        pour.hold_start = -1.0;
      }
    }
    if (progress && (s + 1) % progress_steps == 0)
      progress(std::llround(stepper.time() * 1e6), std::llround(progress_total * 1e6));
  }
  return false;
}

// Guard warnings, final packing and the statistics every DEM run reports.
void finish(Stepper<HertzHistory>& stepper, std::chrono::steady_clock::time_point wall_clock_start,
            double earlier_wall_s, DemResult& result) {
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
  st.mean_awake_fraction =
      stepper.particle_steps() > 0 ? double(stepper.awake_particle_steps()) / double(stepper.particle_steps()) : 1.0;
  st.sleeps = stepper.sleeps();
  st.wakes = stepper.wakes();
  st.asleep_at_end = stepper.sleeping();
  st.pack_s = earlier_wall_s + seconds_since(wall_clock_start);
  st.per_particle_step_s = stepper.particle_steps() > 0 ? st.pack_s / stepper.particle_steps() : 0.0;
}

// Before the loop: a cloud inserted at once (its automatic slab grown until the pool fits), and the
// notes on the slab.
template <class Insert>
void start_pour(const std::vector<double>& radii, double r_max, bool rain, bool auto_slab,
                const WallSet& walls, Insert insert, PourState& pour, DemStats& st) {
  pour::InsertionSlab& slab = pour.slab;
  if (!rain) {
    insert(radii.size());
    // An automatic cloud slab grows upwards until the pool fits (walls take room the estimate ignores).
    const double growth = std::max(4 * r_max, 0.25 * (slab.z_max - slab.z_min));
    pour::InsertionSlab full = slab;
    for (int grow = 0; auto_slab && grow < 40 && pour.next < radii.size(); ++grow) {
      slab = {full.z_max, full.z_max + growth};
      full.z_max = slab.z_max;
      insert(radii.size() - pour.next);
    }
    slab = full;
    if (pour.next < radii.size())
      st.warnings.push_back("cloud insertion placed " + std::to_string(pour.next) + " of " + std::to_string(radii.size()) +
                            " spheres in the slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) +
                            " m (too small for the pool); the rest were not inserted");
  }
  if (auto_slab)
    st.warnings.push_back("assumed: insertion slab z = " + fmt(slab.z_min) + " .. " + fmt(slab.z_max) +
                          " m (cloud at packing fraction <= " + fmt(pour::kCloudPackingFraction) + ")");
  if (slab.z_max > walls.height)
    st.warnings.push_back("insertion slab reaches z = " + fmt(slab.z_max) + " m, above the container height " +
                          fmt(walls.height) + " m (the outer wall is continued upwards)");
}

}  // namespace

DemResult dem_pack(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress,
                   const DemCheckpoints& checkpoints) {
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
  if (prm.stiffness_scale != 1.0) st.shortcuts.push_back("stiffness_scale = " + fmt(prm.stiffness_scale));
  if (prm.settle_displacement_fraction > 0)
    st.shortcuts.push_back("settle_displacement_fraction = " + fmt(prm.settle_displacement_fraction));
  if (prm.sleeping)
    st.shortcuts.push_back("sleeping (sleep_speed = " + fmt(prm.sleep_speed) + " m/s, sleep_time = " + fmt(prm.sleep_time) +
                           " s, wake_speed = " + fmt(prm.wake_speed) + " m/s)");

  // Insertion slab.
  const bool rain = prm.pouring == DemParameters::Pouring::rain;
  const bool auto_slab = prm.insertion_z_max == 0;  // a cloud sized here (a rain slab comes resolved)
  PourState pour;
  pour.slab = pour::insertion_slab(scene, radii);

  // Stepper.
  const dem::StepperSettings settings = stepper_settings(scene, st.dt_s, pour.slab.z_max, threads);
  const Material particle = dem_material(scene.particle_material, prm), wall = dem_material(scene.wall_material, prm);
  const auto pp = dem::hertz_history_params(particle, particle, scene.particle_particle);
  const auto pw = dem::hertz_history_params(particle, wall, scene.particle_wall);
  Stepper<HertzHistory> stepper(walls, pp, pw, settings, static_cast<int>(radii.size()));
  const double density = scene.particle_material.density;
  Rng rng(scene.seed ^ 0x9e3779b97f4a7c15ULL);

  auto insert = [&](std::size_t count) {
    const auto& p = stepper.particles();
    const auto placed =
        pour::place_spheres(walls, p.position, p.radius, p.count, radii, pour.next, count, pour.slab, rng, kAttempts);
    for (const Vec3& c : placed) stepper.add(c, Vec3(0, 0, -prm.initial_velocity), radii[pour.next++], density);
  };

  // Rain: a batch every time a sphere released at the top of the slab has fallen through it.
  const double batch_time = pour::rain_batch_time(prm, pour.slab);
  const std::int64_t batch_steps = std::max<std::int64_t>(1, std::llround(batch_time / st.dt_s));
  const std::uint64_t fingerprint = pool_fingerprint(scene, radii, st.dt_s);
  if (checkpoints.resume) {
    read_checkpoint(checkpoints.path, fingerprint, stepper, pour, rng);
    st.warnings = pour.warnings;
  } else {
    start_pour(radii, r_max, rain, auto_slab, walls, insert, pour, st);
    pour.insertion_done = !rain;
    pour.warnings = st.warnings;
  }
  st.insertion_z_min = pour.slab.z_min;
  st.insertion_z_max = pour.slab.z_max;

  const bool checkpointing = !checkpoints.path.empty();
  std::optional<StopDeferral> deferral;  // SIGINT/SIGTERM then end the loop with a checkpoint
  if (checkpointing) deferral.emplace();
  CheckpointClock clock(checkpoints);
  auto save = [&] {
    const auto start = std::chrono::steady_clock::now();
    const double wall_s = pour.earlier_wall_s + seconds_since(wall_clock_start);
    write_checkpoint(checkpoints.path, fingerprint, stepper, pour, rng, wall_s);
    ++st.checkpoints_written;
    st.checkpoint_s += seconds_since(start);
  };
  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(prm.max_time / st.dt_s));
  const double still_limit = prm.settle_displacement_fraction * 2 * r_min;  // 0: the motion rule is off
  st.settled = step_until_settled(stepper, prm, still_limit, max_steps, prm.max_time, progress, pour, clock, checkpointing,
                                  [&](std::int64_t s) {
                                    if (!pour.insertion_done && s % batch_steps == 0) {
                                      const std::size_t want = pour::rain_count_due(prm, pour.batches, batch_steps,
                                                                                    st.dt_s, radii.size());
                                      if (want > pour.next) insert(want - pour.next);
                                      ++pour.batches;
                                      return pour.next == radii.size();
                                    }
                                    return pour.insertion_done;
                                  },
                                  save);

  if (pour.next < radii.size() && rain)
    st.warnings.push_back("rain insertion placed " + std::to_string(pour.next) + " of " + std::to_string(radii.size()) +
                          " spheres before the time limit (rate " + fmt(prm.insertion_rate) + " /s, slab z = " +
                          fmt(pour.slab.z_min) + " .. " + fmt(pour.slab.z_max) + " m)");
  if (!st.settled)
    st.warnings.push_back("not settled within dem.max_time = " + fmt(prm.max_time) + " s (kinetic energy per sphere " +
                          fmt(stepper.kinetic_energy() / std::max(1, stepper.size())) + " J, max speed " +
                          fmt(stepper.max_speed()) + " m/s)");
  st.resumes = pour.resumes;
  st.settled_by = pour.settled_by;
  finish(stepper, wall_clock_start, pour.earlier_wall_s, result);
  if (progress) progress(std::llround(prm.max_time * 1e6), std::llround(prm.max_time * 1e6));
  return result;
}

}  // namespace packbed
