#pragma once
// The overlap projection's push, owned here once: how far a pair of spheres, or a sphere and a
// wall, is pushed apart when it overlaps by more than a tolerance. Used by the end-of-pour
// projection's sweeps, on the world's arrays and on threads (rigid_world.cpp, grouped_projection.cpp).
#include <algorithm>

#include "core/vec.hpp"
#include "geometry/wall.hpp"

namespace packbed::rigid {

// A pair's overlap beyond tolerance_rel x the smaller radius, as the push that parts it to a gap
// of half the tolerance (0 if none: a push to exactly touching is undone by round-off), along n
// (from b to a).
inline double pair_push(const Vec3& xa, double ra, const Vec3& xb, double rb, double tolerance_rel, Vec3& n) {
  const Vec3 d = xa - xb;
  // Most pairs are apart: skip the square root when the centres are clearly farther than touching.
  const double touching = ra + rb;
  if (d.squaredNorm() > touching * touching * (1 + 1e-9)) return 0.0;
  const double dist = d.norm();
  const double overlap = touching - dist;
  const double clearance = tolerance_rel * std::min(ra, rb);
  if (overlap <= clearance || dist == 0) return 0.0;
  n = d / dist;
  return overlap + 0.5 * clearance;
}

// Pushes that part both spheres over-relax: a pair is parted by this multiple of its push. A bed
// at the end of a pour rests a little compressed in every contact, and a push that only just parts
// a pair hands the excess to the next pair in line, so it leaves the bed about a layer per sweep;
// parting 1.9 times as far carries it further each sweep (successive over-relaxation, which
// converges for factors below 2 when both spheres of a pair move). On b with 3 inserts 1.8 took the
// final projection from 4,958 to 1,358 sweeps and moved the bulk porosity by 1e-8 (bench/README.md
// "Eighth version"); 1.9 took the full preset b bed from 1,532 to 1,261 and the nine half-bed
// designs from 46,101 to 41,216 in all, the bulk within 8e-6 ("Less serial work"). Not for a push
// that moves one sphere only (the final projection's upward sweeps): there the excess of each push
// is carried into the next pair up and compounds.
constexpr double kOverRelaxation = 1.9;

// Parts a pair by kOverRelaxation x `push` along n (from b to a), each sphere moving by its share
// of the inverse masses (an obstacle, inverse mass 0, stays where it is).
inline void part_pair(Vec3& xa, double inv_mass_a, Vec3& xb, double inv_mass_b, double push, const Vec3& n) {
  const double step = kOverRelaxation * push / (inv_mass_a + inv_mass_b);
  xa += (inv_mass_a * step) * n;
  xb -= (inv_mass_b * step) * n;
}

// Moves a sphere off a wall it overlaps by more than tolerance_rel x its radius, to a gap of half
// that; returns whether it moved.
inline bool push_off_wall(const Wall& wall, Vec3& x, double r, double tolerance_rel) {
  const WallPoint wp = closest_point(wall, x);
  const double overlap = r - wp.distance;
  if (overlap <= tolerance_rel * r) return false;
  x += (overlap + 0.5 * tolerance_rel * r) * wp.normal;
  return true;
}

}  // namespace packbed::rigid
