#pragma once
// The active-set step of drop and roll: which of the touching contacts carry the sphere, and where
// gravity moves it. The admissible directions at a contact set are the cone {v : n_i . v >= 0}; the
// quasi-static (frictionless, no inertia) motion is the projection of gravity onto that cone
// (Moreau decomposition), and the contacts with a positive multiplier are the active ones. The
// sphere is at rest when the projection vanishes, i.e. when "up" lies in the cone spanned by the
// contact normals (gravity inside the cone of the supports).
#include <vector>

#include "core/vec.hpp"

namespace packbed::drop {

struct ConeProjection {
  std::vector<int> active;   // indices into the normals, multiplier > 0, in increasing order
  std::vector<double> multipliers;  // same order as `active`
  Vec3 direction = Vec3::Zero();     // projected gravity direction; zero at rest
  bool at_rest() const { return direction.squaredNorm() == 0.0; }
};

// Projects -e_z onto {v : normals[i] . v >= 0}. Enumerates active sets of up to three contacts
// (at most three normals are needed in 3-D, Caratheodory); `eps` is the tolerance on multipliers
// and on the complementarity checks (a support carrying less than eps of the weight is let go:
// it is a contact at its equator). Degenerate sets (parallel normals) are skipped.
ConeProjection project_gravity(const std::vector<Vec3>& normals, double eps = 1e-8);

}  // namespace packbed::drop
