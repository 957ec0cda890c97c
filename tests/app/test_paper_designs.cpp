// Levelling in every design of the paper (systems a-g, every insert and plate count of its tables
// 4-6), packed by drop: the analysis never fails because narrow cells fill slowly, and the cells it
// sets apart are exactly ones that admit only part of the size distribution.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "app/pack_run.hpp"
#include "app/scene_options.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "geometry/wall_set.hpp"

using namespace packbed;

namespace {

struct Design {
  std::string preset;
  std::optional<int> inserts, plates;
};

std::vector<Design> paper_designs() {
  std::vector<Design> out;
  for (const char* p : {"a", "b", "c", "d", "e"})
    for (int i = 0; i <= 7; ++i) out.push_back({p, i, std::nullopt});
  for (int plates : {4, 8, 16}) out.push_back({"f", std::nullopt, plates});
  for (int i : {0, 3, 6})
    for (int plates : {0, 4, 8, 16}) out.push_back({"g", i, plates});
  return out;
}

// The reduced beds are too short for the paper's 30 mm windows: window_height sets smaller ones
// before the bed is checked against them.
Scene design_scene(const Design& d, std::optional<std::int64_t> particles, std::optional<double> window_height = {}) {
  SceneOptions o;
  o.preset = d.preset;
  o.inserts = d.inserts;
  o.plates = d.plates;
  o.particles = particles;
  Scene raw = scene_from_options(o);
  if (window_height) raw.analysis.window_height = *window_height;
  Scene s = resolve(raw);
  check_bed_fits_windows(s);
  return s;
}

// The level as it was before cells had levels of their own: the lowest top of the non-empty columns
// (the report's column width, a grid centred on the axis) lying wholly inside the outer face.
double lowest_column_top(const Packing& p, double w, double R) {
  const int n = std::max(1, static_cast<int>(std::floor(2 * R / w)));
  std::vector<double> top(static_cast<std::size_t>(n * n), -INFINITY);
  for (Eigen::Index i = 0; i < p.radii.size(); ++i) {
    const int a = static_cast<int>(std::floor((p.centres(0, i) + 0.5 * n * w) / w));
    const int b = static_cast<int>(std::floor((p.centres(1, i) + 0.5 * n * w) / w));
    if (a < 0 || b < 0 || a >= n || b >= n) continue;
    double& t = top[static_cast<std::size_t>(a * n + b)];
    t = std::max(t, p.centres(2, i) + p.radii[i]);
  }
  double lowest = INFINITY;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x0 = -0.5 * n * w + a * w, y0 = -0.5 * n * w + b * w;
      const double fx = std::max(std::fabs(x0), std::fabs(x0 + w)), fy = std::max(std::fabs(y0), std::fabs(y0 + w));
      if (fx * fx + fy * fy <= R * R) lowest = std::min(lowest, top[static_cast<std::size_t>(a * n + b)]);
    }
  return lowest;
}

// What holds in every design: a bulk porosity, the under-filled cells are slow cells lying below the
// bed's top, and the windows cover exactly the cells not set apart.
void check_levelled(const Scene& scene, const PackRun& run) {
  const AnalysisReport& r = run.analysis;
  CHECK(r.bulk_mean > 0.3);
  CHECK(r.bulk_mean < 0.6);
  double covered = 0.0;
  for (const CellPorosity& c : r.cells) {
    INFO(c.cell.name);
    if (c.under_filled) {
      CHECK_FALSE(c.admits_all_sizes);
      CHECK(c.z_max < r.bed_z_max);
      CHECK(c.level < r.level);
    } else {
      CHECK(c.z_max == r.bed_z_max);
    }
    const bool excluded = std::find(r.excluded_cells.begin(), r.excluded_cells.end(), c.cell.name) != r.excluded_cells.end();
    CHECK(excluded == (c.under_filled || (!c.accessible && scene.analysis.exclude_inaccessible)));
    if (!excluded) covered += c.cell.area;
  }
  for (const PorosityWindow& w : r.windows) CHECK(w.free_volume == Approx(covered * scene.analysis.window_height).epsilon(1e-12));
  CHECK(r.under_filled_cells.empty() == r.warnings.empty());
}

// Packs every design at 12,000 spheres (a third of the default bed) and analyses it with 5 mm windows;
// returns how many of them the rule before per-cell levels could not analyse.
int check_designs(const std::vector<Design>& designs) {
  int failed_before = 0;
  for (const Design& d : designs) {
    const Scene scene = design_scene(d, 12000, 0.005);
    INFO("preset " << d.preset << ", inserts " << d.inserts.value_or(-1) << ", plates " << d.plates.value_or(-1));
    const PackRun run = pack_and_analyse(scene, "drop", 1, nullptr, table_analysis());
    check_levelled(scene, run);
    const double old_level = lowest_column_top(run.packing, run.analysis.column_width, outer_face_radius(scene));
    if (old_level - run.analysis.max_radius - run.analysis.floor_margin < scene.analysis.window_height) ++failed_before;
  }
  return failed_before;
}

}  // namespace

TEST_CASE("levelling holds in the paper's designs with 16 plates (drop, 12,000 spheres)", "[regression]") {
  // At this size the narrow wedges round the axis hold the lowest column top near the floor: the rule
  // before per-cell levels failed in g with 16 plates.
  CHECK(check_designs({{"f", std::nullopt, 16}, {"g", 0, 16}, {"g", 3, 16}, {"g", 6, 16}}) >= 1);
}

TEST_CASE("levelling holds in every design of the paper (drop, 12,000 spheres)", "[regression][slow]") {
  const std::vector<Design> designs = paper_designs();
  CHECK(designs.size() == 55);
  CHECK(check_designs(designs) >= 1);
}

TEST_CASE("levelling: g with 3 inserts and 16 plates at the default 40,000 spheres (drop)", "[regression]") {
  const Scene scene = design_scene({"g", 3, 16}, std::nullopt);
  const PackRun run = pack_and_analyse(scene, "drop", 1, nullptr, table_analysis());
  check_levelled(scene, run);
  // The sixteen central wedges admit only the two smallest size classes and lag behind the bed.
  CHECK(run.analysis.under_filled_cells.size() == 16);
  for (const std::string& name : run.analysis.under_filled_cells) CHECK(name.rfind("annulus 1 / sector", 0) == 0);
  const double old_level = lowest_column_top(run.packing, run.analysis.column_width, outer_face_radius(scene));
  CHECK(old_level - run.analysis.max_radius < run.analysis.floor_margin);  // the bed the old rule saw: none
  CHECK(run.analysis.bed_z_max - run.analysis.bed_z_min > 2 * scene.analysis.window_height);
}

TEST_CASE("levelling: g with 6 inserts and 16 plates at 8,000 spheres (drop)", "[regression]") {
  const Scene scene = design_scene({"g", 6, 16}, 8000, 0.005);
  const PackRun run = pack_and_analyse(scene, "drop", 1, nullptr, table_analysis());
  check_levelled(scene, run);
  // No cell is slow here (the central wedges admit no particle, the next sectors every size), but the
  // inner ends of those sectors admit only the small sizes: the old rule's lowest column sat there.
  const double old_level = lowest_column_top(run.packing, run.analysis.column_width, outer_face_radius(scene));
  CHECK(old_level < run.analysis.level - run.analysis.max_radius);
  CHECK(std::hypot(run.analysis.level_x, run.analysis.level_y) > 10e-3);
}

TEST_CASE("levelling: 7.5 mm spheres in the 8 mm gaps of b with 7 inserts (drop)", "[regression]") {
  // Every cell admits the one size: the bed level is the lowest column top, nothing is set apart.
  SceneOptions o;
  o.preset = "b";
  o.inserts = 7;
  o.particle_diameter = 0.0075;
  o.particles = 3000;
  const Scene scene = load_scene(o);
  const PackRun run = pack_and_analyse(scene, "drop", 1, nullptr, table_analysis());
  check_levelled(scene, run);
  CHECK(run.analysis.under_filled_cells.empty());
  CHECK(run.analysis.level == lowest_column_top(run.packing, run.analysis.column_width, outer_face_radius(scene)));
}
