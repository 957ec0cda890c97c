#pragma once
// The soft-sphere DEM packer: pours the pool of radii into the scene under gravity (steady rain or a
// cloud dropped at once) with the contact law of LIGGGHTS 3.8 `model hertz tangential history`, and
// runs until the bed has settled or the time limit is reached. The scene must be resolved.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"

namespace packbed {

struct DemStats {
  std::int64_t steps = 0, inserted = 0, requested = 0;
  double physical_time_s = 0, dt_s = 0, rayleigh_time_s = 0;
  double max_overlap_rel = 0;  // largest overlap / smaller diameter seen during the run
  double pack_s = 0;           // wall-clock time of the whole run
  double per_particle_step_s = 0;  // pack_s / sum over steps of the spheres present
  double final_kinetic_energy = 0;  // [J], translational + rotational, whole bed
  bool settled = false;
  std::string settled_by;  // "kinetic energy" (dem.settle_*), "motion" (dem.settle_displacement_fraction) or ""
  std::vector<std::string> warnings;  // also every assumption the packer made (insertion region, ...)
  double final_max_overlap_rel = 0;  // largest overlap / smaller diameter in the final packing
  double insertion_z_min = 0, insertion_z_max = 0;  // the slab actually used [m]
  // The most threads the stepper ran on: the requested count, fewer on fewer processors or below
  // 600 spheres per thread (packers/dem/stepper.hpp). Results do not depend on it.
  int threads_used = 0;
  int checkpoints_written = 0;  // this segment's (DemCheckpoints)
  double checkpoint_s = 0;      // wall-clock time spent writing them
  int resumes = 0;              // times the run was resumed from a checkpoint
  // Sleeping (dem.sleeping): awake sphere-steps over all sphere-steps (1 without sleeping), the times
  // a sphere fell asleep or was woken, and the spheres asleep at the end.
  double mean_awake_fraction = 1;
  std::int64_t sleeps = 0, wakes = 0;
  int asleep_at_end = 0;
  // The shortcuts this run took (e.g. "stiffness_scale = 0.1"), each to be checked against a plain run.
  std::vector<std::string> shortcuts;
};

struct DemResult {
  Packing packing;
  DemStats stats;
};

// Checkpoints of a long pour: the stepper and the pour's own state (insertion, settling clock,
// random stream, notes) written to `path` every `every_s` seconds of wall time and when a stop is
// requested (SIGINT/SIGTERM under a StopDeferral, core/stop_request.hpp); the run then throws
// DemInterrupted. A run resumed from the file ends with the same packing, bit for bit, as the run
// that was never stopped (same seed; any thread count).
struct DemCheckpoints {
  std::string path;     // "" = none
  double every_s = 300;  // wall-clock seconds between checkpoints; 0 = only on a stop request
  bool resume = false;  // start from the checkpoint at `path`
};

struct DemInterrupted : std::runtime_error {
  DemInterrupted(const std::string& message, double physical_time) : std::runtime_error(message), physical_time_s(physical_time) {}
  double physical_time_s;  // where the checkpoint stands
};

// threads: OpenMP threads (>= 1); the result is deterministic for a given seed and thread count.
// Throws std::runtime_error if the state becomes non-finite (names the particle and step), and
// StateFileError if a checkpoint to resume from is unreadable or of another scene or pool.
DemResult dem_pack(const Scene& scene, const std::vector<double>& radii, int threads,
                   const Progress& progress = {}, const DemCheckpoints& checkpoints = {});

}  // namespace packbed
