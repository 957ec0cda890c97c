#include "geometry/scene_plan.hpp"

#include "core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/scene_resolve.hpp"
#include "core/size_distribution.hpp"
#include "geometry/wall_set.hpp"

namespace packbed {
namespace {

std::string num(double v) { return number_text(v); }

// Every size must fit some cell (else the pour cannot place it); cells no size fits are warned about.
void check_cells(Scene& s, const ScenePlan& plan) {
  const RegionCell* widest = nullptr;
  for (const CellPlan& c : plan.cells)
    if (!widest || c.cell.max_radius > widest->max_radius) widest = &c.cell;
  const double d_max = max_diameter(s.sizes), d_min = min_diameter(s.sizes);
  if (widest && d_max / 2 > widest->max_radius)
    throw InputError("particles.sizes", "a particle of diameter " + num(d_max) + " m fits into no cell: the widest cell ('" +
                                            widest->name + "') admits diameters up to " + num(2 * widest->max_radius) + " m");
  std::vector<RegionCell> cells;
  for (const CellPlan& c : plan.cells) cells.push_back(c.cell);
  const std::vector<std::string> empty = inaccessible_cells(cells, d_min / 2);
  if (!empty.empty())
    s.warnings.push_back(std::to_string(empty.size()) + " of " + std::to_string(cells.size()) +
                         " cells admit no particle and stay empty: " + joined(empty));
  const std::vector<std::string> partly = partly_admitting_cells(s, plan);
  if (!partly.empty())
    s.warnings.push_back(std::to_string(partly.size()) + " of " + std::to_string(cells.size()) +
                         " cells admit only part of the size distribution and fill more slowly than the bed: " +
                         joined(partly));
}

// particles.fill_height without a count: the count that fills it at the assumed (low) porosity.
void count_from_fill_height(Scene& s, double area) {
  ParticleAmount& a = s.amount;
  if (!a.fill_height || a.count) return;
  const double count = std::ceil(area * *a.fill_height * (1 - a.assumed_porosity) / mean_particle_volume(s.sizes));
  if (!(count <= static_cast<double>(kMaxParticles)))
    throw InputError("particles.fill_height", num(*a.fill_height) + " m needs about " + num(count) +
                                                  " particles, more than the " + std::to_string(kMaxParticles) +
                                                  " a run can hold");
  a.count = static_cast<std::int64_t>(count);
  s.assumptions.push_back("particle count " + std::to_string(*a.count) + " from fill height " + num(*a.fill_height) +
                          " m assumes porosity " + num(a.assumed_porosity) +
                          " (an upper bound; packing stops at the fill height)");
}

// A bed expected above the container top would spill: the packers would place spheres outside it.
void check_bed_fits_container(const Scene& s, const ScenePlan& plan) {
  if (s.amount.fill_height || plan.expected_bed_height <= s.container.height) return;
  throw InputError("particles.count", std::to_string(*s.amount.count) + " particles make a bed about " +
                                          num(plan.expected_bed_height) + " m high (at packing fraction " +
                                          num(kExpectedPackingFraction) + " over the free area " +
                                          num(plan.free_area) + " m^2), above the container height " +
                                          num(s.container.height) + " m");
}

}  // namespace

double free_area(const Scene& s) {
  const double R = outer_face_radius(s);
  double area = M_PI * R * R;
  double tubes = 0.0;
  for (double r : s.inserts.radii) {
    area -= 2 * M_PI * r * s.inserts.thickness;
    tubes += 2 * M_PI * r * s.inserts.thickness;
  }
  if (s.plates.count > 0 && s.plates.thickness > 0) {  // plate material: what the cells leave of the disk
    double cells = 0.0;
    for (const RegionCell& c : region_cells(s)) cells += c.area;
    area -= std::max(0.0, M_PI * R * R - cells - tubes);
  }
  return std::max(area, 0.0);
}

double expected_bed_height(const Scene& s, double area, double packing_fraction) {
  const double from_count = s.amount.count ? static_cast<double>(*s.amount.count) * mean_particle_volume(s.sizes) /
                                                 (area * packing_fraction)
                                           : INFINITY;
  return s.amount.fill_height ? std::min(*s.amount.fill_height, from_count) : from_count;
}

ScenePlan plan_scene(const Scene& s) {
  ScenePlan plan;
  plan.outer_face = outer_face_radius(s);
  plan.free_area = free_area(s);
  for (const RegionCell& c : region_cells(s)) {
    CellPlan cp{c, {}};
    for (std::size_t k = 0; k < s.sizes.classes.size(); ++k)
      if (s.sizes.classes[k].diameter / 2 <= c.max_radius * (1 + 1e-12)) cp.classes.push_back(k);
    plan.cells.push_back(std::move(cp));
  }
  plan.expected_bed_height = expected_bed_height(s, plan.free_area);
  return plan;
}

std::vector<std::string> partly_admitting_cells(const Scene& s, const ScenePlan& plan) {
  std::vector<std::string> names;
  for (const CellPlan& c : plan.cells)
    if (!c.classes.empty() && c.classes.size() < s.sizes.classes.size())
      names.push_back(c.cell.name + " (diameters up to " + num(2 * c.cell.max_radius) + " m)");
  return names;
}

ScenePlan resolve_with_plan(Scene& s) {
  ScenePlan plan = plan_scene(s);
  check_cells(s, plan);
  count_from_fill_height(s, plan.free_area);
  if (!s.amount.count) {
    s.amount.count = 40000;
    s.assumptions.push_back(std::string("no particle amount given: 40000 particles"));
  }
  plan.expected_bed_height = expected_bed_height(s, plan.free_area);
  check_bed_fits_container(s, plan);
  return plan;
}

}  // namespace packbed
