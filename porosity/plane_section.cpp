#include "porosity/plane_section.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "core/size_distribution.hpp"
#include "geometry/region_cells.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/cell_section.hpp"
#include "porosity/cross_section.hpp"

namespace packbed::porosity {
namespace {

// Radius of the disc where a sphere meets a plane at distance `d` from its centre; 0 when it misses.
double cut_radius(double r, double d) { return std::fabs(d) < r ? std::sqrt((r - d) * (r + d)) : 0.0; }

// The outer edge of the outer wall: its face plus the tubes' thickness (centred on D/2 with thick
// inserts, see outer_face_radius), or the face itself when the wall has no thickness.
double outer_wall_edge(const Scene& scene, double face) { return std::max(face, scene.container.diameter - face); }

// Where a cell's porosity is written: its middle radius at its middle angle; a whole annulus at 45
// degrees, the innermost disk at the axis, an innermost wedge at 0.6 of its radius (its narrow end is
// at the axis). The room there sizes the label.
void place_label(const RegionCell& cell, CellCut& cut) {
  double rho = 0.5 * (cell.r_min + cell.r_max), theta = M_PI / 4;
  cut.label_room = cell.r_max - cell.r_min;
  if (cell.split) {
    theta = 0.5 * (cell.theta_min + cell.theta_max);
    if (cell.r_min == 0.0) rho = 0.6 * cell.r_max;
    const double across = rho * (cell.theta_max - cell.theta_min) - 2 * cell.half_thickness;
    cut.label_room = std::max(0.0, std::min(cut.label_room, across));
  } else if (cell.r_min == 0.0) {
    rho = 0.0;
    cut.label_room = 2 * cell.r_max;
  }
  cut.label_x = rho * std::cos(theta);
  cut.label_y = rho * std::sin(theta);
}

// The discs' areas inside each cell's free cross-section, and the porosities from them.
void measure_cells(HorizontalSection& h, const std::vector<RegionCell>& cells) {
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const RegionCell& cell = cells[k];
    const CrossSection section = cell_section(cell);
    CellCut cut;
    cut.cell = k;
    cut.free_area = cell.area;
    for (const SectionDisc& d : h.discs) {
      const double c = std::hypot(d.u, d.v);
      if (c + d.radius < cell.r_min || c - d.radius > cell.r_max) continue;  // cannot reach the annulus
      cut.solid_area += disk_area_in(section, d.u, d.v, d.radius);
    }
    cut.porosity = cut.free_area > 0 ? 1.0 - cut.solid_area / cut.free_area : std::nan("");
    place_label(cell, cut);
    h.free_area += cut.free_area;
    h.solid_area += cut.solid_area;
    h.cells.push_back(cut);
  }
  h.porosity = h.free_area > 0 ? 1.0 - h.solid_area / h.free_area : std::nan("");
}

// The s-interval where a*s lies in [lo, hi], intersected into [s_min, s_max].
void clip_linear(double a, double lo, double hi, double& s_min, double& s_max) {
  if (std::fabs(a) < 1e-15) {
    if (lo > 0.0 || hi < 0.0) s_max = -std::numeric_limits<double>::infinity();
    return;
  }
  const double s1 = lo / a, s2 = hi / a;
  s_min = std::max(s_min, std::min(s1, s2));
  s_max = std::min(s_max, std::max(s1, s2));
}

// A plate in the vertical plane: the interval of the trace, s (cos delta, sin delta) in the plate's
// frame with delta the angle between them, that lies in its solid; false when the plane misses it.
bool plate_in_plane(const Plate& p, double angle, double face, WallRect& rect) {
  const double delta = angle - p.angle;
  double s_min = -face, s_max = face;
  clip_linear(std::cos(delta), p.r_inner, p.r_outer, s_min, s_max);
  clip_linear(std::sin(delta), -p.half_thickness, p.half_thickness, s_min, s_max);
  if (!(s_min <= s_max)) return false;
  rect = {s_min, s_max, 0.0, p.z_top};
  return true;
}

}  // namespace

double mid_bed(const AnalysisReport& analysis) { return 0.5 * (analysis.bed_z_min + analysis.bed_z_max); }

double default_section_angle(const Scene& scene) {
  const int m = static_cast<int>(scene.plates.angles.size());
  if (m == 0) return 0.0;
  const double first = *std::min_element(scene.plates.angles.begin(), scene.plates.angles.end());
  return first + (m % 2 == 0 ? M_PI / m : M_PI / (2 * m));
}

HorizontalSection horizontal_section(const Packing& packing, const Scene& scene, double z) {
  HorizontalSection h;
  h.z = z;
  const WallSet walls = build_walls(scene);
  h.outer_face = walls.radius;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i) {
    const double r = packing.radii[i], rho = cut_radius(r, z - packing.centres(2, i));
    if (rho > 0)
      h.discs.push_back({i, packing.centres(0, i), packing.centres(1, i), rho, nearest_class(scene.sizes, 2 * r)});
  }
  for (const Wall& wall : walls.walls) {
    if (std::holds_alternative<OuterWall>(wall)) h.rings.push_back({walls.radius, outer_wall_edge(scene, walls.radius)});
    if (const Tube* t = std::get_if<Tube>(&wall); t && z <= t->z_top) h.rings.push_back({t->r_inner, t->r_outer});
    if (const Plate* p = std::get_if<Plate>(&wall); p && z <= p->z_top)
      h.plates.push_back({p->angle, p->r_inner, p->r_outer, p->half_thickness});
  }
  measure_cells(h, region_cells(scene));
  return h;
}

VerticalSection vertical_section(const Packing& packing, const Scene& scene, double angle) {
  VerticalSection v;
  v.angle = angle;
  const WallSet walls = build_walls(scene);
  v.outer_face = walls.radius;
  v.height = walls.height;
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i) {
    const double x = packing.centres(0, i), y = packing.centres(1, i), r = packing.radii[i];
    const double rho = cut_radius(r, -x * sa + y * ca);  // distance from the plane along its normal
    if (rho > 0) v.discs.push_back({i, x * ca + y * sa, packing.centres(2, i), rho, nearest_class(scene.sizes, 2 * r)});
  }
  const double edge = outer_wall_edge(scene, walls.radius);
  for (const Wall& wall : walls.walls) {
    if (std::holds_alternative<Floor>(wall)) v.walls.push_back({-edge, edge, 0.0, 0.0});
    if (std::holds_alternative<OuterWall>(wall)) {
      v.walls.push_back({-edge, -walls.radius, 0.0, walls.height});
      v.walls.push_back({walls.radius, edge, 0.0, walls.height});
    }
    if (const Tube* t = std::get_if<Tube>(&wall)) {
      v.walls.push_back({-t->r_outer, -t->r_inner, 0.0, t->z_top});
      v.walls.push_back({t->r_inner, t->r_outer, 0.0, t->z_top});
    }
    WallRect rect;
    if (const Plate* p = std::get_if<Plate>(&wall); p && plate_in_plane(*p, angle, walls.radius, rect)) v.walls.push_back(rect);
  }
  return v;
}

}  // namespace packbed::porosity
