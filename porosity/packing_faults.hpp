#pragma once
// What is wrong with a packing as given, before any porosity is believed: spheres outside the
// container, spheres deep in a wall, pairs deep in each other. A packer's bed has none of these
// beyond the tolerance; a file may have any (wrong units, another container, a broken export).
#include <cstdint>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/overlaps.hpp"

namespace packbed::porosity {

// Overlaps deeper than this fraction of the (smaller) diameter are faults: a settled DEM pour stays
// below 1 %, so 5 % leaves room for a still-moving bed and none for spheres that share space.
constexpr double overlap_tolerance = 0.05;

struct PackingFaults {
  double tolerance = overlap_tolerance;
  std::int64_t outside_container = 0;   // centre below the floor, above the top or beyond the outer face
  std::int64_t in_walls = 0;            // inside the container, overlapping a wall by > tolerance * d
  std::int64_t overlapping_pairs = 0;   // overlapping each other by > tolerance * smaller d
  double max_overlap_relative = 0.0;    // deepest pair overlap / smaller diameter
  double max_wall_overlap_relative = 0.0;  // deepest wall overlap / diameter (all spheres inside)

  bool any() const { return outside_container + in_walls + overlapping_pairs > 0; }
  // One sentence per kind of fault, for `warnings` (empty when there is none).
  std::vector<std::string> messages(std::int64_t spheres) const;
};

// Whether the centre lies inside the container: above the floor, below the top, within the outer face.
bool centre_in_container(const WallSet& walls, const Vec3& x);

PackingFaults find_faults(const Packing& packing, const WallSet& walls, const std::vector<Overlap>& overlaps);

}  // namespace packbed::porosity
