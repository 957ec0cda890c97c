#pragma once
// Porosity against the distance from the nearest wall (outer wall, tube faces, plate faces and edges),
// by the shell method: uniform points in the free space of the bed span, binned by their horizontal
// distance to the nearest wall, each bin's porosity the fraction of its points outside every sphere.
// Monte Carlo, so each bin carries its standard error.
#include <cstdint>
#include <functional>
#include <vector>

#include "porosity/monte_carlo.hpp"

namespace packbed::porosity {

struct WallDistanceBin {
  double distance = 0.0;  // bin centre [m]
  double porosity = 1.0;
  double standard_error = 0.0;
  std::int64_t points = 0;
};

std::vector<WallDistanceBin> wall_distance_profile(const SphereLocator& spheres, const FreeSpace& free_space,
                                                   const std::function<double(double, double)>& wall_distance,
                                                   double bound_radius, double z_min, double z_max, double bin,
                                                   double max_distance, std::int64_t points, std::uint64_t seed);

}  // namespace packbed::porosity
