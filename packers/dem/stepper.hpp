#pragma once
// Time stepper of the soft-sphere DEM: velocity Verlet with rotation (as LAMMPS/LIGGGHTS nve/sphere),
// contact forces from a Verlet list with skin, wall contacts from each sphere's own wall list.
// The contact law is a template parameter (see contact/contact_model.hpp): no virtual call per contact.
// Instantiated in stepper.cpp for the compositions packbed uses (HertzHistory).
//
// Determinism: loops over spheres use static OpenMP schedules, each thread accumulates into its own
// force buffer and buffers are summed in thread order, so a run is reproducible for a given thread
// count (and, with one thread, bit-identical to a serial run).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/vec.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/contact/contact_model.hpp"
#include "packers/dem/neighbour_list.hpp"
#include "packers/dem/particle_arrays.hpp"

namespace packbed::dem {

struct StepperSettings {
  double dt = 1e-6;                        // [s]
  Vec3 gravity = Vec3(0, 0, -9.81);        // [m/s^2]; tilt it to model an incline
  double skin = 1e-4;                      // [m] Verlet skin; lists rebuilt after skin/2 of motion
  // Hard case "huge initial overlap": the overlap used in the force is limited to overlap_cap * R*, so
  // two spheres created on top of each other separate at a bounded speed instead of exploding.
  double overlap_cap = 0.5;
  // Speeds above this are clamped (and counted), the second guard against blow-ups. inf = off.
  double speed_limit = std::numeric_limits<double>::infinity();
  int threads = 1;
  // Below this many spheres per thread the OpenMP fork/join costs more than it saves (and on a busy
  // machine far more); fewer threads are then used. The choice depends only on the sphere count, so
  // runs stay reproducible for a given thread count.
  int min_particles_per_thread = 600;
};

template <class Model>
class Stepper {
 public:
  using Params = typename Model::Params;
  using History = typename Model::History;

  Stepper(WallSet walls, const Params& particle_particle, const Params& particle_wall,
          const StepperSettings& settings, int capacity);

  // Adds a sphere at rest in rotation; returns its id (ids are consecutive from 0).
  int add(const Vec3& x, const Vec3& v, double radius, double density);

  // One velocity-Verlet step of settings().dt. Throws std::runtime_error naming the sphere and step
  // when a position or velocity becomes NaN or infinite.
  void step();
  void run(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) step();
  }

  ParticleArrays& particles() { return p_; }
  const ParticleArrays& particles() const { return p_; }
  int size() const { return p_.count; }
  const StepperSettings& settings() const { return settings_; }
  const WallSet& walls() const { return walls_; }
  void set_gravity(const Vec3& g) { settings_.gravity = g; }

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t particle_steps() const { return particle_steps_; }
  std::int64_t rebuilds() const { return rebuilds_; }

  // Translational + rotational kinetic energy [J] and the largest speed [m/s] of all spheres.
  double kinetic_energy() const;
  double max_speed() const;
  // Largest overlap / smaller diameter of the pair (own diameter for walls): in the last force
  // evaluation, and the largest seen since construction.
  double current_max_overlap_rel() const { return current_max_overlap_rel_; }
  double max_overlap_rel() const { return max_overlap_rel_; }
  std::int64_t capped_contacts() const { return capped_contacts_; }   // contact-steps with capped overlap
  std::int64_t speed_limited() const { return speed_limited_; }       // sphere-steps with clamped speed
  int touching_pairs() const { return touching_pairs_; }
  int touching_walls() const { return touching_walls_; }

  // Recomputes forces for the current state without moving anything or advancing the tangential
  // springs (tests inspect forces).
  void compute_forces();

 private:
  void rebuild();
  void evaluate_forces(double history_dt);  // history_dt = 0: forces only, spring history not advanced
  void kick_drift();  // half kick + drift; tracks displacement since the last rebuild
  void kick();        // second half kick, non-finite guard, speed limit

  WallSet walls_;
  Params pp_, pw_;
  StepperSettings settings_;
  ParticleArrays p_;
  Eigen::Matrix3Xd reference_position_;  // positions at the last rebuild
  CompressedRows pairs_, wall_rows_;
  std::vector<History> pair_history_, wall_history_;
  std::vector<Eigen::Matrix3Xd> thread_force_, thread_torque_;
  int threads_ = 1;                   // requested
  // Per-thread tallies, padded so that threads do not share a cache line; reused every step.
  struct alignas(64) ThreadTally {
    double max_overlap_rel = 0.0;
    double max_displacement2 = 0.0;
    std::int64_t capped = 0, limited = 0;
    int pairs = 0, walls = 0;
    int first_bad = -1;
  };
  std::vector<ThreadTally> tally_;
  int team_size() const {
    const int by_count = 1 + p_.count / std::max(1, settings_.min_particles_per_thread);
    return std::max(1, std::min(threads_, by_count));
  }
  bool needs_rebuild_ = true;
  bool forces_valid_ = false;
  double max_displacement2_ = 0.0;
  double time_ = 0.0;
  std::int64_t steps_ = 0, particle_steps_ = 0, rebuilds_ = 0;
  double current_max_overlap_rel_ = 0.0, max_overlap_rel_ = 0.0;
  std::int64_t capped_contacts_ = 0, speed_limited_ = 0;
  int touching_pairs_ = 0, touching_walls_ = 0;
};

}  // namespace packbed::dem
