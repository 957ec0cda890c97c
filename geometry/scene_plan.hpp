#pragma once
// The scene plan: every value derived from a scene that needs the geometry (the outer wall's face, the
// free area of each cell, which cells admit which particle sizes, the expected bed height), computed
// here once and read by resolution, `check`, the command line, the report and the tests.
//
// It lives at the top of the geometry layer because it needs the cells (region_cells), which core
// cannot see; porosity, the packers and app all sit above it.
// The one entry to a resolved scene is resolve() (packers/resolve/scene_resolution.hpp), above the
// packers: core's resolve_values(), each packer's own part, then resolve_with_plan() below.
#include <cstddef>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "geometry/region_cells.hpp"

namespace packbed {

// The one packing fraction a bed is expected at before it is packed: 0.55 (porosity 0.45), on the
// loose side of poured beds (0.58-0.64), so the expected height is an upper estimate. It places the
// DEM rain slab above the bed, and a bed expected too short for the analysis windows at this fraction
// is certainly too short.
inline constexpr double kExpectedPackingFraction = 0.55;
// The densest a poured bed gets (random close packing): a bed too short for the analysis windows even
// at the loose fraction above is refused, one too short at this fraction is likely to be (a warning
// before the pour, not an error after it).
inline constexpr double kDensestPackingFraction = 0.64;

struct CellPlan {
  RegionCell cell;                    // geometry, free area (cell.area) and the largest sphere radius
  std::vector<std::size_t> classes;   // indices into scene.sizes.classes of the sizes that fit
};

struct ScenePlan {
  double outer_face = 0.0;  // [m] radius of the outer wall's inner face (outer_face_radius)
  double free_area = 0.0;   // [m^2] cross-section minus tube and plate material
  std::vector<CellPlan> cells;
  double expected_bed_height = 0.0;  // [m] the count at kExpectedPackingFraction over the free area,
                                     // or particles.fill_height when that is lower
};

// The plan of a scene whose geometry and amount are resolved (as resolve() returns it).
ScenePlan plan_scene(const Scene& scene);

// Free cross-section area: the outer face's disk minus tube material (2 pi r t per tube, exact) and
// plate material (exact, from the cells).
double free_area(const Scene& scene);

// Expected bed height of the scene's particles over `free_area` at `packing_fraction`, or the fill
// height when that is lower.
double expected_bed_height(const Scene& scene, double free_area, double packing_fraction = kExpectedPackingFraction);

// Names of the cells that admit some but not all of the particle sizes (they fill slowly and may stay
// below the bed), with the largest diameter each admits.
std::vector<std::string> partly_admitting_cells(const Scene& scene, const ScenePlan& plan);

// The steps of resolution that need the cells, on a scene through resolve_values(): every size must
// fit some cell (cells no size fits, or only some, are warned about), the particle count from a fill
// height or the default 40,000, and a bed expected above the container top refused. Returns the plan
// of the scene so resolved. Part of resolve() (packers/resolve/scene_resolution.hpp); call that.
ScenePlan resolve_with_plan(Scene& scene);

}  // namespace packbed
