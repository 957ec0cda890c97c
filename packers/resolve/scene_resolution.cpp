#include "packers/resolve/scene_resolution.hpp"

#include <utility>

#include "core/scene_resolve.hpp"
#include "geometry/scene_plan.hpp"
#include "packers/dem/dem_plan.hpp"
#include "packers/drop/drop_plan.hpp"
#include "packers/pour/rain_slab.hpp"
#include "packers/rigid/rigid_plan.hpp"

namespace packbed {

Scene resolve(Scene raw) {
  Scene s = resolve_values(std::move(raw));
  resolve_dem(s);
  resolve_drop(s);
  check_rigid_parameters(s);
  const ScenePlan plan = resolve_with_plan(s);
  place_rain_slab(s, plan);
  return s;
}

}  // namespace packbed
