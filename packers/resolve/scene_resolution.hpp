#pragma once
// The one entry to a resolved scene, above the geometry and the packers because it needs both: every
// default filled in, every derived value computed once by its owner, every value checked. In order:
//   core/scene_resolve       container, sizes, materials, contact laws, inserts, plates, amount, analysis;
//   packers/dem/dem_plan     dem's time step, skin, checks and notes;
//   packers/drop/drop_plan   drop's checks and note;
//   packers/rigid/rigid_plan rigid's checks;
//   geometry/scene_plan      the cells, the count from a fill height (or the default), the bed height;
//   packers/pour/rain_slab   the rain slab above the expected bed (dem and rigid pour from it).
// `check`, the command line, the report, the LIGGGHTS deck and the tests all take their scene from here.
// Throws InputError(key, reason) with the scene file's dotted key.
#include "core/scene.hpp"

namespace packbed {

Scene resolve(Scene raw);

}  // namespace packbed
