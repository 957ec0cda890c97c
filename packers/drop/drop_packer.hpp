#pragma once
// `packbed --method drop`: event-driven rigid-sphere sequential deposition ("drop and roll",
// Visscher & Bolsterli 1972). Each sphere enters at a random admissible horizontal position above
// the bed, falls, rolls on one support, rolls in the groove of two and stops where gravity lies in
// the cone of its contact normals. No time step: every stage moves analytically to its next event.
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"

namespace packbed {

struct DropStats {
  std::int64_t placed = 0;        // spheres at rest in the packing
  std::int64_t redrops = 0;       // releases abandoned after max_events_per_sphere and retried
  std::int64_t events = 0;        // motion stages over all spheres (re-dropped attempts included)
  std::int64_t max_events_one_sphere = 0;
  std::int64_t abandoned = 0;     // spheres that found no rest within max_redrops (not in packing)
  double pack_s = 0;              // wall time [s]
  bool reached_fill_height = false;
};

struct DropResult {
  Packing packing;
  DropStats stats;
};

// Packs the pool `radii` (insertion order) into the resolved scene. Stops when the pool is used or,
// if scene.amount.fill_height is set, once the bed level (median column top) reaches it.
// Throws InputError("particles", ...) when no admissible entry position exists for some radius.
// Every sphere's fall starts just above the highest sphere or wall top it could meet: without inertia
// the first contact is the same from any height, so no release height is needed.
DropResult drop_pack(const Scene& scene, const std::vector<double>& radii,
                     const Progress& progress = {});

}  // namespace packbed
