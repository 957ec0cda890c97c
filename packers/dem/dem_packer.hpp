#pragma once
// The soft-sphere DEM packer: pours the pool of radii into the scene under gravity (steady rain or a
// cloud dropped at once) with the contact law of LIGGGHTS 3.8 `model hertz tangential history`, and
// runs until the bed has settled or the time limit is reached. The scene must be resolved.
#include <cstdint>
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
  std::vector<std::string> warnings;  // also every assumption the packer made (insertion region, ...)
  double final_max_overlap_rel = 0;  // largest overlap / smaller diameter in the final packing
  double insertion_z_min = 0, insertion_z_max = 0;  // the slab actually used [m]
  // The most threads the stepper ran on: the requested count, fewer on fewer processors or below
  // 600 spheres per thread (packers/dem/stepper.hpp). Results do not depend on it.
  int threads_used = 0;
};

struct DemResult {
  Packing packing;
  DemStats stats;
};

// threads: OpenMP threads (>= 1); the result is deterministic for a given seed and thread count.
// Throws std::runtime_error if the state becomes non-finite (names the particle and step).
DemResult dem_pack(const Scene& scene, const std::vector<double>& radii, int threads,
                   const Progress& progress = {});

}  // namespace packbed
