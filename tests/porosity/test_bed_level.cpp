// Levelling with cells that admit only part of the size distribution: a bed of large spheres whose
// central wedges (too narrow for them) hold only small spheres, filled to a lower height.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/analysis.hpp"
#include "report/analysis_report.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;

namespace {

constexpr double small_r = 1.0e-3, large_r = 1.5e-3;
constexpr double small_top = 0.020, large_top = 0.050;

// Random sequential addition: small spheres below small_top first (they go everywhere, the wedges
// included), then large ones below large_top (they fit only outside the wedges).
Packing two_size_bed(const Scene& scene, std::uint64_t seed) {
  const WallSet walls = build_walls(scene);
  Rng rng(seed);
  const double R = walls.radius;
  CellGrid grid(Vec3(-R, -R, 0), Vec3(R, R, large_top), 2 * large_r);
  std::vector<Vec3> xs;
  std::vector<double> rs;
  auto add = [&](double r, double top, int attempts) {
    for (int a = 0; a < attempts; ++a) {
      double x, y;
      rng.in_disk(R - r, x, y);
      const Vec3 p(x, y, rng.uniform(r, top - r));
      bool ok = admits(walls, p, r);
      if (ok)
        grid.for_each_candidate(p, 2 * large_r, [&](std::int32_t j) {
          if ((xs[static_cast<std::size_t>(j)] - p).norm() < r + rs[static_cast<std::size_t>(j)]) ok = false;
        });
      if (!ok) continue;
      grid.insert(static_cast<std::int32_t>(xs.size()), p);
      xs.push_back(p);
      rs.push_back(r);
    }
  };
  add(small_r, small_top, 400000);
  add(large_r, large_top, 1000000);
  Packing pk;
  pk.centres.resize(3, static_cast<Eigen::Index>(xs.size()));
  pk.radii.resize(static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    pk.centres.col(static_cast<Eigen::Index>(i)) = xs[i];
    pk.radii[static_cast<Eigen::Index>(i)] = rs[i];
  }
  return pk;
}

// The rule before cells had levels of their own: the lowest top over the non-empty columns (w wide,
// centred grid) lying wholly inside the outer face R.
double lowest_column_top(const Packing& p, double w, double R) {
  const int n = static_cast<int>(std::floor(2 * R / w));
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
      if (fx * fx + fy * fy <= R * R && std::isfinite(top[static_cast<std::size_t>(a * n + b)]))
        lowest = std::min(lowest, top[static_cast<std::size_t>(a * n + b)]);
    }
  return lowest;
}

}  // namespace

TEST_CASE("levelling: wedges that admit only the small spheres do not hold the bed's level down", "[unit]") {
  // One 1 mm tube at r = 10 mm, 16 plates of 1 mm: the 16 central wedges admit spheres up to 1.21 mm.
  Scene s = porosity_fixtures::scene_with(0.06, 1, 1e-3, 16, 1e-3, 0.0, 0.06);
  s.analysis.window_height = 0.01;
  s.analysis.window_count = 3;
  const Packing p = two_size_bed(s, 3);
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport r = analyse(p, s, o);

  // The lowest column top over the whole cross-section is in the wedges, at most small_top; the level
  // comes from the outer sectors, filled to large_top (random sequential addition leaves their top
  // ragged in the narrow sectors, so only "well above the wedges" is asserted).
  INFO("level " << r.level << " at " << r.level_x << ", " << r.level_y);
  CHECK(lowest_column_top(p, r.column_width, outer_face_radius(s)) <= small_top);
  CHECK(r.level > small_top + 4 * large_r);
  CHECK(r.level <= large_top);
  int wedges = 0;
  double outer_area = 0.0;
  for (const CellPorosity& c : r.cells) {
    INFO(c.cell.name << " max_radius " << c.cell.max_radius << " level " << c.level);
    if (c.cell.annulus == 0) {
      ++wedges;
      CHECK_FALSE(c.admits_all_sizes);
      CHECK(c.under_filled);
      CHECK(c.level <= small_top + 1e-12);
      CHECK(c.level > 0.5 * small_top);
      CHECK(c.z_max == Approx(c.level - c.cell.max_radius).epsilon(1e-12));  // its own filled span
      CHECK(c.porosity > 0.3);
      CHECK(c.porosity < 0.97);  // sparse (random sequential addition in a narrow wedge), not empty
    } else {
      CHECK(c.admits_all_sizes);
      CHECK_FALSE(c.under_filled);
      CHECK(c.z_max == r.bed_z_max);
      outer_area += c.cell.area;
    }
  }
  CHECK(wedges == 16);
  CHECK(r.under_filled_cells.size() == 16);
  CHECK(r.excluded_cells.size() == 16);
  for (const PorosityWindow& w : r.windows) CHECK(w.free_volume == Approx(outer_area * 0.01).epsilon(1e-12));
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("16 cells") == 0);
  const nlohmann::json j = to_json(r)["porosity"];
  CHECK(j["under_filled_cells"].size() == 16);
  CHECK(j["cells"][0]["under_filled"].get<bool>());
  CHECK(j["cells"][0]["level"].get<double>() == r.cells[0].level);
}

TEST_CASE("levelling: with every cell admitting every size the level is the lowest column top", "[unit]") {
  // Only small spheres: every cell is a bulk cell, nothing is under-filled, and the level is that of
  // the cross-section's columns (the rule before cells had their own levels).
  Scene s = porosity_fixtures::scene_with(0.06, 1, 1e-3, 16, 1e-3, 0.0, 0.06);
  s.analysis.window_height = 0.005;
  s.analysis.window_count = 2;
  const Packing p = porosity_fixtures::rsa_packing(s, small_r, 0.03, 100000, 7, 200000);
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport r = analyse(p, s, o);
  CHECK(r.under_filled_cells.empty());
  CHECK(r.warnings.empty());
  for (const CellPorosity& c : r.cells) CHECK(c.admits_all_sizes);
  CHECK(r.level == lowest_column_top(p, r.column_width, outer_face_radius(s)));
}
