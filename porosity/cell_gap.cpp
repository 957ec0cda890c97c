#include "porosity/cell_gap.hpp"

#include "core/size_distribution.hpp"
#include "geometry/scene_plan.hpp"

namespace packbed::porosity {

double cell_gap(const RegionCell& cell) { return 2 * cell.max_radius; }

double design_gap_over_d(const std::vector<CellGap>& cells, double D_over_d) {
  double area = 0, weighted = 0;
  for (const CellGap& c : cells) {
    if (!c.accessible) continue;
    area += c.area;
    weighted += c.area * c.gap_over_d;
  }
  return area > 0 ? weighted / area : D_over_d;
}

double planned_gap_over_d(const Scene& scene) {
  const double d = mean_diameter(scene.sizes);
  std::vector<CellGap> cells;
  for (const CellPlan& c : plan_scene(scene).cells) cells.push_back({c.cell.area, cell_gap(c.cell) / d, !c.classes.empty()});
  return design_gap_over_d(cells, scene.container.diameter / d);
}

}  // namespace packbed::porosity
