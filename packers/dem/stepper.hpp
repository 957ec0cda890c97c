#pragma once
// Time stepper of the soft-sphere DEM: velocity Verlet with rotation (as LAMMPS/LIGGGHTS nve/sphere),
// contact forces from a Verlet list with skin, wall contacts from each sphere's own wall list.
// The contact law is a template parameter (see contact/contact_model.hpp): no virtual call per contact.
// Instantiated in stepper.cpp for the compositions packbed uses (HertzHistory).
//
// Threads and determinism: a step is two parallel regions (half kick + drift; forces, then sums +
// half kick), each thread on one block of slots. Each sphere's force is written by the thread that
// owns its slot only: a pair (i < j) adds its force to i in i's row and stores the reaction on j in
// the pair's slot; after a barrier j sums the reactions of its incoming pairs in list order. No
// per-thread buffers to clear or reduce, and the sums come in the same order for any thread count,
// so runs are bit-identical for 1, 2, ... threads.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/binary_state.hpp"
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
  // Reorder the slots by cell at every neighbour-list rebuild (contact history follows the spheres;
  // ids() maps slots back to insertion order). Keeps a thread's block of slots a compact slab of the
  // bed, so threads share only the spheres on the slab faces instead of every cache line. Off by
  // default so that callers which follow a sphere by its slot (the unit tests) keep working.
  bool sort_spatially = false;
  // Below this many spheres per thread the OpenMP fork/join costs more than it saves (and on a busy
  // machine far more); fewer threads are then used. The choice depends only on the sphere count, so
  // runs stay reproducible for a given thread count.
  int min_particles_per_thread = 600;
  // Sleeping (a shortcut; 0 = off): a sphere whose speed and surface spin speed stay below
  // sleep_speed for sleep_steps steps is frozen (no force, no motion, its contacts with other
  // sleepers not evaluated). It wakes when a touching awake sphere moves faster than wake_speed, or
  // when one of its contacts opens (a support or a neighbour has left).
  double sleep_speed = 0.0;        // [m/s]
  std::int64_t sleep_steps = 0;
  double wake_speed = 0.0;         // [m/s]
};

template <class Model>
class Stepper {
 public:
  using Params = typename Model::Params;
  using History = typename Model::History;

  Stepper(WallSet walls, const Params& particle_particle, const Params& particle_wall,
          const StepperSettings& settings, int capacity);

  // Adds a sphere at rest in rotation; returns its slot, which is also its id (ids are consecutive
  // from 0). With settings.sort_spatially the slot changes at the next rebuild; ids() follows it.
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
  // Insertion id of the sphere in each slot (the identity unless settings.sort_spatially).
  const std::vector<std::int32_t>& ids() const { return id_; }
  const StepperSettings& settings() const { return settings_; }
  // Threads the next step runs on: settings.threads, fewer for few spheres or processors; not
  // omp_get_max_threads() (OMP_NUM_THREADS, omp_set_num_threads), which the stepper ignores.
  int threads_used() const { return team_size(); }
  // The most threads a force evaluation has run on since construction, as OpenMP formed the team.
  int largest_team() const { return largest_team_; }
  const WallSet& walls() const { return walls_; }

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t particle_steps() const { return particle_steps_; }
  std::int64_t rebuilds() const { return rebuilds_; }

  // Translational + rotational kinetic energy [J] and the largest speed [m/s] of all spheres.
  double kinetic_energy() const;
  double max_speed() const;
  // Largest overlap / smaller diameter of the pair (own diameter for walls): in the last force
  // evaluation, and the largest seen since construction. With sleepers, a step's figures and the
  // touching counts below cover only the contacts it evaluated; compute_forces() evaluates all.
  double current_max_overlap_rel() const { return current_max_overlap_rel_; }
  double max_overlap_rel() const { return max_overlap_rel_; }
  std::int64_t capped_contacts() const { return capped_contacts_; }   // contact-steps with capped overlap
  std::int64_t speed_limited() const { return speed_limited_; }       // sphere-steps with clamped speed
  int touching_pairs() const { return touching_pairs_; }
  int touching_walls() const { return touching_walls_; }
  // Sleeping (settings.sleep_speed > 0): spheres asleep now, sphere-steps spent awake, and the
  // times a sphere fell asleep or was woken since construction.
  int sleeping() const { return sleeping_; }
  std::int64_t awake_particle_steps() const { return awake_particle_steps_; }
  std::int64_t sleeps() const { return sleeps_; }
  std::int64_t wakes() const { return wakes_; }

  // Recomputes forces for the current state without moving anything or advancing the tangential
  // springs (tests inspect forces).
  void compute_forces();

  // Everything a step reads (spheres, forces, lists, contact history, rebuild reference) and every
  // counter: a stepper built with the same walls, laws, settings and capacity that reads it back
  // continues bit for bit, on any thread count (packers/dem/stepper_state.cpp).
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);

 private:
  void rebuild();
  struct ThreadTally;
  void reorder(const std::vector<std::int32_t>& old_slot);  // slot s takes the sphere of old_slot[s]
  // history_dt = 0: forces only, spring history not advanced. then_kick: finish the step with the
  // second half kick in the same parallel region.
  void evaluate_forces(double history_dt, bool then_kick);
  void kick_drift();  // half kick + drift; tracks displacement since the last rebuild
  void half_kick(int i, ThreadTally& tally);  // second half kick of sphere i, non-finite guard, speed limit
  void update_sleep(int i, ThreadTally& tally);  // after the kick: wake, count still steps, fall asleep
  void report_non_finite(int slot) const;
  void balance_blocks();  // block_start_ for the current team, lists and count

  WallSet walls_;
  Params pp_, pw_;
  StepperSettings settings_;
  ParticleArrays p_;
  Eigen::Matrix3Xd reference_position_;  // positions at the last rebuild
  std::vector<std::int32_t> id_;  // insertion id of the sphere in each slot
  // Sleeping, per slot: frozen or not, steps spent slow, and the wake flag set by any thread's pair
  // loop this step (atomic writes of 1) and read after the barrier by the slot's owner.
  std::vector<std::uint8_t> asleep_, wake_;
  std::vector<std::int32_t> still_steps_;
  CompressedRows pairs_, wall_rows_, incoming_;
  std::vector<History> pair_history_, wall_history_;
  // What pair k (i < j) does to j, stored by i's thread and summed by j's (see the top of the file).
  struct Reaction {
    Vec3 force, torque;
  };
  std::vector<Reaction> reaction_;
  // Thread b works on slots block_start_[b] .. block_start_[b+1], blocks of about equal work (list
  // entries plus a per-sphere constant), set at each rebuild: with equal slot counts a bed dense at the
  // bottom and still raining on top left one thread idle half the time.
  std::vector<int> block_start_;
  int threads_ = 1;                   // requested
  // Per-thread tallies, padded so that threads do not share a cache line; reused every step.
  struct alignas(64) ThreadTally {
    double max_overlap_rel = 0.0;
    double max_displacement2 = 0.0;
    std::int64_t capped = 0, limited = 0;
    int pairs = 0, walls = 0;
    int fell_asleep = 0, woke = 0;
    int first_bad = -1;
  };
  std::vector<ThreadTally> tally_;
  // Results do not depend on the team (see the top of the file), only the speed does: no more threads
  // than processors, whose barriers would wait for descheduled threads.
  int team_size() const {
    const int by_count = 1 + p_.count / std::max(1, settings_.min_particles_per_thread);
    return std::max(1, std::min({threads_, by_count, processors_}));
  }
  int processors_ = 1;
  int largest_team_ = 0;
  bool needs_rebuild_ = true;
  bool forces_valid_ = false;
  double max_displacement2_ = 0.0;
  double time_ = 0.0;
  std::int64_t steps_ = 0, particle_steps_ = 0, rebuilds_ = 0;
  double current_max_overlap_rel_ = 0.0, max_overlap_rel_ = 0.0;
  std::int64_t capped_contacts_ = 0, speed_limited_ = 0;
  int touching_pairs_ = 0, touching_walls_ = 0;
  int sleeping_ = 0;
  int sleep_changes_since_balance_ = 0;
  std::int64_t awake_particle_steps_ = 0, sleeps_ = 0, wakes_ = 0;
};

}  // namespace packbed::dem
