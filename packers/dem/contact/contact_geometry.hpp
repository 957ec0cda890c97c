#pragma once
// What a contact law needs to know about one touching pair (or sphere and wall), in the convention
// of LIGGGHTS/LAMMPS granular pair styles: the normal points from j (or the wall) towards i, the
// overlap is positive when touching, and forces returned are the forces acting on i.
#include <Eigen/Geometry>  // cross products

#include "core/vec.hpp"

// Contact laws are evaluated in the innermost loop; GCC declines to inline them on size alone,
// which costs about a third of the step time.
#if defined(__GNUC__)
#define PACKBED_DEM_INLINE inline __attribute__((always_inline))
#else
#define PACKBED_DEM_INLINE inline
#endif

namespace packbed::dem {

struct ContactGeometry {
  Vec3 normal;            // unit vector from j (or the wall) to i
  double overlap = 0.0;   // delta > 0 [m], possibly capped by the caller (see Stepper)
  double r_eff = 0.0;     // R* = R_i R_j / (R_i + R_j); R_i for a wall
  double m_eff = 0.0;     // m* = m_i m_j / (m_i + m_j); m_i for a wall
};

}  // namespace packbed::dem
