#pragma once
// `packbed --method rigid`: a rigid-sphere pour. The spheres enter exactly as in the DEM pour (the
// scene's [dem] pouring, slab, rate and initial velocity) and fall under gravity; contacts are hard
// (impulses with Coulomb friction and Newton restitution, see rigid_world.hpp), so the time step is
// set by how far a sphere moves per step, not by a contact stiffness, and spheres at rest sleep.
// The pour ends when it has settled (every sphere asleep, or none awake fast enough to wake another
// for the sleep time) or at rigid.max_time; overlaps left by the solver are then
// projected away, so the packing is overlap-free to 1e-9 of the radius like a drop bed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"

namespace packbed {

struct RigidStats {
  std::int64_t requested = 0, inserted = 0;
  std::int64_t steps = 0;
  double dt_s = 0.0, physical_time_s = 0.0;  // the shortest step (with adaptive steps), the time poured
  double longest_dt_s = 0.0;
  double mean_sweeps_per_step = 0.0;
  std::int64_t unconverged_steps = 0;   // steps whose sweeps hit their limit
  int largest_sweep_limit = 0;          // rigid.max_sweeps, or more in a deep awake bed
  double mean_awake_fraction = 0.0;     // awake spheres per step over the spheres present at the end
  double mean_contacts_per_step = 0.0;
  double mean_solves_per_contact = 0.0; // contact updates per step over contacts (sweeps skip converged ones)
  int threads_used = 1;
  std::int64_t neighbour_list_builds = 0;
  std::int64_t final_projection_sweeps = 0;  // of the final overlap removal
  double list_walk_fraction = 0.0;      // of the awake spheres' steps, those that found contacts from a list
  std::int64_t sleeps = 0, wakes = 0;
  std::int64_t asleep_at_end = 0;       // before the final overlap removal
  double max_overlap_rel_run = 0.0;     // largest overlap / radius at the end of the pour, before the final projection
  double final_max_overlap_rel = 0.0;   // in the returned packing
  double final_kinetic_energy = 0.0;    // [J] before the final overlap removal
  // Every sphere asleep, or none awake faster than the wake speed for sleep_time, before
  // rigid.max_time.
  bool settled = false;
  double sleep_speed = 0.0, sleep_time = 0.0, wake_speed = 0.0, bounce_threshold = 0.0;
  double pack_s = 0.0;
  std::vector<std::string> warnings;    // and the values the packer chose (assumed: ...)
};

struct RigidResult {
  Packing packing;
  RigidStats stats;
};

// The scene must be resolved. `threads` share the contact finding and the sweeps; the packing depends
// on the seed only, not on the thread count.
RigidResult rigid_pack(const Scene& scene, const std::vector<double>& radii, int threads,
                       const Progress& progress = {});

}  // namespace packbed
