#pragma once
// The checks of the rigid.* keys, owned here once: resolve() (packers/resolve/scene_resolution.hpp)
// runs them on every scene, and rigid_pack on the scene it is given (a library caller may have edited
// a resolved scene). What the pour derives from them (its time step, sleep thresholds) is the packer's
// world_settings, reported as assumed when the scene leaves it open.
#include "core/scene.hpp"

namespace packbed {

// Each rigid.* value finite and in range; InputError with the key.
void check_rigid_parameters(const Scene& scene);

}  // namespace packbed
