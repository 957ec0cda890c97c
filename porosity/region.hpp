#pragma once
// An analysis region: a z-slab times a horizontal cross-section (annulus, sector, box, ...), and the
// exact volume of a sphere inside it. Wall material is simply not part of the cross-section, so the
// region's volume is its free volume.
#include "core/vec.hpp"
#include "porosity/cross_section.hpp"

namespace packbed::porosity {

struct Region {
  double z_min = 0.0;
  double z_max = 0.0;
  CrossSection section;
};

// Free volume of the region [m^3].
double volume(const Region& region);

// Volume of the sphere (centre, radius) inside the region [m^3], accurate to ~1e-12 relative.
// Slices wholly inside a piece use the closed form pi [r^2 (u2-u1) - (u2^3-u1^3)/3]; slices cut by
// a piece's boundary are integrated over z: the cross-section disk's area inside the piece, with the
// z range split wherever that disk becomes tangent to a boundary or passes a vertex, and
// Gauss-Legendre in a cosine-mapped variable on each part (the map makes the square-root and
// three-halves-power behaviour at the split points analytic, so the rule converges exponentially).
double sphere_volume_in(const Region& region, const Vec3& centre, double radius);

// Volume of the sphere between heights z1 < z2 (the slab closed form).
double sphere_slab_volume(double z_centre, double radius, double z1, double z2);

// Volume of the lens common to two overlapping spheres (0 when apart).
double overlap_volume(double r1, double r2, double distance);

// A cross-section that is a plain annulus.
CrossSection annulus_section(double a_min, double a_max);

}  // namespace packbed::porosity
