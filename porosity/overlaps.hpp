#pragma once
// Pairs of overlapping spheres: the lens each pair shares, where it lies, and how deep it is. DEM beds
// carry small overlaps (a settled pour stays below 1 % of a diameter); a packing read from a file may
// carry any.
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "core/vec.hpp"

namespace packbed::porosity {

struct Overlap {
  std::int32_t i = 0, j = 0;  // the pair, i < j
  Vec3 point;            // contact point: on the line of centres, in the middle of the lens
  double volume = 0.0;   // of the lens [m^3]
  double depth = 0.0;    // r_i + r_j - distance [m]
  double relative = 0.0; // depth over the smaller diameter
};

// Every overlapping pair among `ids`. The search grid spans the ids' bounding box, so the caller
// passes only centres inside the container: one stray sphere far away would blow the grid up.
std::vector<Overlap> find_overlaps(const Packing& packing, const std::vector<std::int32_t>& ids, double max_radius);

}  // namespace packbed::porosity
