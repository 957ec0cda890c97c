#pragma once
// Where the rain of the two pours (dem, rigid) enters: the slab dem.insertion_z_min..insertion_z_max.
// Its placement needs the expected bed height of the scene plan, so resolve()
// (packers/resolve/scene_resolution.hpp) runs place_rain_slab after the plan; the pours then read the
// slab from the scene (insertion.hpp).
#include "core/scene.hpp"
#include "geometry/scene_plan.hpp"

namespace packbed {

// The rain slab, when the scene gives none: from 5 largest diameters above the expected bed, 10 deep,
// kept inside the container (with a warning when the container leaves less than 2 diameters). A cloud
// is sized by the packer for its pool. Every slab, placed or given, then passes check_insertion_slab.
void place_rain_slab(Scene& scene, const ScenePlan& plan);

// The slab's own rule: dem.insertion_z_min below dem.insertion_z_max, and that inside the container.
// InputError with the key. place_rain_slab runs it on the scene's slab, and the pours
// (pour::insertion_slab) on the scene they are given, which a library caller may have edited.
void check_insertion_slab(const Scene& scene);

}  // namespace packbed
