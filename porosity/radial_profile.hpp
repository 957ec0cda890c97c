#pragma once
// Radial porosity profile by the surface method: at radius rho the porosity is the fraction of the
// free part of the cylindrical surface {r = rho, z_min <= z <= z_max} that lies outside every sphere.
// Spheres touch a wall face only at points, so the profile is exactly 1 at every wall face.
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "core/scene.hpp"
#include "core/vec.hpp"
#include "geometry/region_cells.hpp"

namespace packbed::porosity {

struct ProfilePoint {
  double distance = 0.0;  // from the outer wall's inside face [m]
  double radius = 0.0;    // from the axis [m]
  double porosity = 1.0;
};

// Fraction of the circle of radius rho (about the axis) that is wall material: thick tubes (1 inside
// their material) and plates (their solid {u >= inner, |v| <= h} on the circle).
double wall_fraction_on_circle(const Scene& scene, double rho);

// Sample points at distance k * spacing from the outer wall face (k = 0, 1, ...) while rho > 0, plus
// one at every tube face; radii inside thick tube material are skipped. Only the spheres in `ids` (all when empty) count.
std::vector<ProfilePoint> surface_profile(const Packing& packing, const std::vector<std::int32_t>& ids,
                                          const Scene& scene, double z_min, double z_max, double spacing);

// Shell method: the exact porosity of each thin annular shell [R - (k+1) spacing, R - k spacing]
// over [z_min, z_max] within the given cells (wall material and cells left out do not count);
// `distance` and `radius` are the shell's mid-points. Smoother and coarser than the surface method.
std::vector<ProfilePoint> shell_profile(const Packing& packing, const std::vector<std::int32_t>& ids,
                                        const std::vector<RegionCell>& cells, double outer_radius, double z_min,
                                        double z_max, double spacing);

// Area of the cylinder {r = rho, z_min <= z <= z_max} inside one sphere [m^2].
double sphere_area_on_cylinder(const Vec3& centre, double radius, double rho, double z_min, double z_max);

}  // namespace packbed::porosity
