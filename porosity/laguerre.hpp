#pragma once
// Radical (Laguerre) tessellation of the packing: local packing fraction per particle and a pore size
// distribution. CGAL's Regular_triangulation_3 stays inside the implementation.
//
// - Cells whose dual vertices (the power centres of the incident regular tetrahedra) all lie in the
//   particle's own region cell, at least 0.1 d from any wall, are closed polyhedra inside the free
//   space: their volume is exact (pyramids on the faces dual to the incident edges).
// - Every other cell reaches a wall, the floor or the levelled top and is clipped there: its volume is
//   measured by Monte Carlo over a box around the particle (point in the cell when its power distance
//   to the particle is the smallest among the particle's neighbours and it lies in the particle's own
//   region cell), `clip_points` points each (relative error ~ 1/sqrt(clip_points)).
// - Pores: each regular tetrahedron's power centre whose point lies in the domain is a pore centre;
//   its diameter is twice the distance to the nearest of the four sphere surfaces (the largest empty
//   sphere there, exact for equal radii).
#include <cstdint>
#include <functional>
#include <vector>

#include "core/packing.hpp"
#include "core/vec.hpp"

namespace packbed::porosity {

struct LaguerreResult {
  std::vector<double> cell_volume;             // per reference particle [m^3]
  std::vector<double> local_packing_fraction;  // sphere volume / cell volume
  std::vector<char> clipped;
  std::vector<double> pore_diameters;          // [m], pores centred in the reference z range
  std::int64_t hidden = 0;                     // particles without a cell (overlapping, hidden in the power diagram)
};

// `region_of(x)` is the region-cell index of a point (-1 outside the domain: wall material, below
// the floor, above the top); `wall_distance(x)` the distance to the nearest wall or domain face.
LaguerreResult laguerre_analysis(const Packing& packing, const std::vector<std::int32_t>& particles,
                                 const std::vector<std::int32_t>& references, double pore_z_min, double pore_z_max,
                                 const std::function<int(const Vec3&)>& region_of,
                                 const std::function<double(const Vec3&)>& wall_distance, int clip_points,
                                 std::uint64_t seed);

}  // namespace packbed::porosity
