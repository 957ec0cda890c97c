// The analysis report on small random packings: exact against Monte Carlo, windows against cells,
// profile against bulk, levelling, inaccessible cells, errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "porosity/analysis.hpp"
#include "porosity/region.hpp"
#include "report/analysis_report.hpp"
#include "porosity_fixtures.hpp"

using namespace packbed;

namespace {

Scene small_scene(int tubes, int plates, double t) {
  Scene s = porosity_fixtures::scene_with(0.04, tubes, t, plates, t, 0.0, 0.06);
  s.analysis.window_height = 0.01;
  s.analysis.window_count = 3;
  s.seed = 11;
  return s;
}

}  // namespace

TEST_CASE("exact and Monte Carlo window porosities agree within 4 sigma", "[physics]") {
  Scene s = small_scene(1, 4, 1e-3);
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 3, 300000);
  REQUIRE(p.size() > 500);
  s.analysis.porosity_method = AnalysisParameters::PorosityMethod::mc;
  s.analysis.mc_points = 1'500'000;
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport r = analyse(p, s, o);
  REQUIRE(r.windows.size() == 3);
  for (const PorosityWindow& w : r.windows) {
    REQUIRE(w.mc_porosity.has_value());
    INFO("window " << w.z_min << " exact " << w.exact_porosity << " mc " << *w.mc_porosity << " se " << *w.mc_standard_error);
    CHECK(std::fabs(w.exact_porosity - *w.mc_porosity) < 4 * *w.mc_standard_error);
    CHECK(*w.mc_standard_error < 1e-3);
    CHECK(w.porosity == *w.mc_porosity);
  }
  CHECK(r.bulk_mean == *r.mc_bulk_mean);
  CHECK(std::fabs(r.exact_bulk_mean - *r.mc_bulk_mean) < 4 * *r.mc_standard_error);
  // Same seed and settings: the same Monte Carlo numbers.
  const AnalysisReport again = analyse(p, s, o);
  CHECK(again.windows[1].mc_porosity == r.windows[1].mc_porosity);
}

TEST_CASE("one window over the bed span equals the sum over the cells", "[unit]") {
  Scene s = small_scene(2, 3, 0.0);
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 5, 200000);
  AnalysisOptions o;
  o.structure = false;
  AnalysisReport r = analyse(p, s, o);
  s.analysis.window_count = 1;
  s.analysis.window_height = r.bed_z_max - r.bed_z_min;
  r = analyse(p, s, o);
  double solid = 0.0, free = 0.0;
  for (const CellPorosity& c : r.cells) {
    solid += c.solid_volume;
    free += c.free_volume;
  }
  CHECK(r.windows[0].solid_volume == Approx(solid).epsilon(1e-10));
  CHECK(r.windows[0].free_volume == Approx(free).epsilon(1e-12));
  CHECK(r.windows[0].z_min == Approx(r.bed_z_min));
  CHECK(r.bulk_std == 0.0);
}

TEST_CASE("surface profile is 1 at walls and integrates back to the bed's porosity", "[physics]") {
  Scene s = small_scene(1, 0, 0.0);  // one volume-less tube
  s.analysis.profile_bin = 1.5e-3 / 200;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 9, 200000);
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport r = analyse(p, s, o);
  REQUIRE(r.profile.size() > 100);
  CHECK(r.profile.front().distance == 0.0);
  CHECK(r.profile.front().porosity == 1.0);
  // At the volume-less tube (sampled exactly at its radius).
  const double tube = s.inserts.radii[0];
  int at_tube = 0;
  for (const porosity::ProfilePoint& q : r.profile)
    if (std::fabs(q.radius - tube) < 1e-12) {
      ++at_tube;
      CHECK(q.porosity == 1.0);
    }
  CHECK(at_tube == 1);
  // Area-weighted trapezoid of the solid fraction over the cross-section = solid of the bed span.
  double solid_area = 0.0;
  for (std::size_t k = 0; k + 1 < r.profile.size(); ++k) {
    const auto& a = r.profile[k];
    const auto& b = r.profile[k + 1];
    solid_area += 0.5 * ((1 - a.porosity) * a.radius + (1 - b.porosity) * b.radius) * 2 * M_PI * (a.radius - b.radius);
  }
  double solid = 0.0, free = 0.0;
  for (const CellPorosity& c : r.cells) {
    solid += c.solid_volume;
    free += c.free_volume;
  }
  const double bed_porosity = 1 - solid / free;
  const double profile_porosity = 1 - solid_area * (r.bed_z_max - r.bed_z_min) / free;
  CHECK(profile_porosity == Approx(bed_porosity).margin(2e-4));
}

TEST_CASE("cells no sphere fits into are flagged and left out of the bulk", "[unit]") {
  Scene s = porosity_fixtures::scene_with(0.06, 2, 1e-3, 16, 1e-3, 0.0, 0.06);
  s.analysis.window_height = 0.01;
  s.analysis.window_count = 2;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 13, 150000);
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport r = analyse(p, s, o);
  int inaccessible = 0;
  double accessible_area = 0.0;
  for (const CellPorosity& c : r.cells) {
    if (!c.accessible) {
      ++inaccessible;
      CHECK(c.solid_volume == 0.0);
      CHECK(c.porosity == 1.0);
    } else {
      accessible_area += c.cell.area;
    }
  }
  CHECK(inaccessible == 16);  // the innermost annulus' wedges (D'/2 = 8.6 mm at 22.5 degrees)
  // The profile is exactly 1 on both faces of each 1 mm tube.
  int faces = 0;
  for (const porosity::ProfilePoint& q : r.profile)
    for (double t : s.inserts.radii)
      for (double face : {t - 0.5e-3, t + 0.5e-3})
        if (std::fabs(q.radius - face) < 1e-12) {
          ++faces;
          CHECK(q.porosity == 1.0);
        }
  CHECK(faces == 4);
  CHECK(r.excluded_cells.size() == 16);
  CHECK(r.windows[0].free_volume == Approx(accessible_area * 0.01).epsilon(1e-12));
  s.analysis.exclude_inaccessible = false;
  const AnalysisReport all = analyse(p, s, o);
  CHECK(all.excluded_cells.empty());
  CHECK(all.bulk_mean > r.bulk_mean);
}

TEST_CASE("levelling: spheres above the lowest column top are excluded", "[unit]") {
  Scene s = small_scene(0, 0, 0.0);
  Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.045, 100000, 17, 200000);
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport base = analyse(p, s, o);
  CHECK(base.level <= 0.045 + 1e-12);
  CHECK(base.level > 0.04);
  // A tower of spheres on top does not raise the level; the porosities are untouched.
  const Eigen::Index n = static_cast<Eigen::Index>(p.size());
  p.centres.conservativeResize(3, n + 5);
  p.radii.conservativeResize(n + 5);
  for (int k = 0; k < 5; ++k) {
    p.centres.col(n + k) = Vec3(0.001, 0.002, 0.05 + 0.003 * k);
    p.radii[n + k] = 1.5e-3;
  }
  const AnalysisReport tower = analyse(p, s, o);
  CHECK(tower.level == base.level);
  CHECK(tower.spheres_below_level == base.spheres_below_level);
  CHECK(tower.bulk_mean == Approx(base.bulk_mean).epsilon(1e-12));  // the mean diameter moves by an ulp
}

TEST_CASE("a bed too short for the windows is an input error on analysis.window_height", "[unit]") {
  Scene s = small_scene(0, 0, 0.0);
  s.analysis.window_height = 0.05;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.03, 100000, 19, 50000);
  try {
    analyse(p, s);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.key() == "analysis.window_height");
  }
}

TEST_CASE("shell profile: exact shells add up to the bed's solid volume", "[physics]") {
  Scene s = small_scene(1, 0, 0.0);  // volume-less tube: the shells tile the cross-section exactly
  s.analysis.profile_bin = 0.5e-3;
  const Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 31, 150000);
  AnalysisOptions o;
  o.structure = false;
  o.shell_profile = true;
  o.window_profiles = true;
  const AnalysisReport r = analyse(p, s, o);
  REQUIRE(r.shell_profile.size() == 40);
  REQUIRE(r.window_profiles.size() == 3);
  double solid_cells = 0.0;
  for (const CellPorosity& c : r.cells) solid_cells += c.solid_volume;
  const double H = r.bed_z_max - r.bed_z_min, R = s.container.diameter / 2;
  double solid_shells = 0.0;
  for (std::size_t k = 0; k < r.shell_profile.size(); ++k) {
    const double rho2 = R - k * 0.5e-3, rho1 = std::max(0.0, rho2 - 0.5e-3);
    solid_shells += (1 - r.shell_profile[k].porosity) * M_PI * (rho2 * rho2 - rho1 * rho1) * H;
  }
  CHECK(solid_shells == Approx(solid_cells).epsilon(1e-9));
  CHECK(r.shell_profile.front().porosity > r.shell_profile[4].porosity);  // the wall's void layer
  std::ostringstream w;
  write_window_profiles_csv(w, r);
  CHECK(w.str().rfind("distance_m,window_1,window_2,window_3\n", 0) == 0);
}

TEST_CASE("overlap volume: brute force over pairs, and its subtraction from the windows", "[unit]") {
  Scene s = small_scene(0, 0, 0.0);
  Packing p = porosity_fixtures::rsa_packing(s, 1.5e-3, 0.05, 100000, 37, 150000);
  // Make overlaps: copy every 10th sphere shifted by 0.4 r in a fixed direction.
  const Eigen::Index n0 = static_cast<Eigen::Index>(p.size());
  std::vector<Eigen::Index> src;
  for (Eigen::Index i = 0; i < n0; i += 10)
    if (p.centres(2, i) < 0.035) src.push_back(i);
  p.centres.conservativeResize(3, n0 + static_cast<Eigen::Index>(src.size()));
  p.radii.conservativeResize(n0 + static_cast<Eigen::Index>(src.size()));
  for (std::size_t k = 0; k < src.size(); ++k) {
    p.centres.col(n0 + static_cast<Eigen::Index>(k)) = p.centres.col(src[k]) + Vec3(0.6e-3, 0, 0);
    p.radii[n0 + static_cast<Eigen::Index>(k)] = 1.5e-3;
  }
  AnalysisOptions o;
  o.structure = false;
  const AnalysisReport plain = analyse(p, s, o);
  double brute = 0.0;
  std::vector<double> in_window(plain.windows.size(), 0.0);
  for (Eigen::Index i = 0; i < p.radii.size(); ++i)
    for (Eigen::Index j = i + 1; j < p.radii.size(); ++j) {
      if (p.centres(2, i) > plain.level || p.centres(2, j) > plain.level) continue;
      const double dist = (p.centres.col(i) - p.centres.col(j)).norm();
      const double v = porosity::overlap_volume(p.radii[i], p.radii[j], dist);
      if (v <= 0) continue;
      brute += v;
      const double zc = p.centres(2, i) + (p.centres(2, j) - p.centres(2, i)) * (p.radii[i] - 0.5 * (p.radii[i] + p.radii[j] - dist)) / dist;
      for (std::size_t w = 0; w < plain.windows.size(); ++w)
        if (zc >= plain.windows[w].z_min && zc < plain.windows[w].z_max) in_window[w] += v;
    }
  REQUIRE(brute > 0);
  CHECK(plain.overlap_volume_total == Approx(brute).epsilon(1e-12));
  o.subtract_overlaps = true;
  const AnalysisReport sub = analyse(p, s, o);
  CHECK(sub.overlaps_subtracted);
  for (std::size_t w = 0; w < plain.windows.size(); ++w)
    CHECK(plain.windows[w].solid_volume - sub.windows[w].solid_volume == Approx(in_window[w]).margin(1e-18));
}
