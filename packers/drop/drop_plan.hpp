#pragma once
// drop's part of resolution, owned here once: the checks of the drop.* keys and drop's note.
// resolve() (packers/resolve/scene_resolution.hpp) runs it on every scene.
#include "core/scene.hpp"

namespace packbed {

// Each drop.* value in range (InputError with the key), and a warning that drop.release_height,
// when given, has no effect.
void resolve_drop(Scene& scene);

}  // namespace packbed
