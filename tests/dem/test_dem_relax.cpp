// dem_relax on a small drop-and-roll bed: the hybrid drop+dem method's DEM half. Invariants only
// (containment, overlaps, potential energy, identity at zero time, determinism).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/input_error.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/dem_packer.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;

namespace {

// 22 mm plain cylinder, 2 mm glass spheres (soft, as the pour tests), resolved by hand.
Scene relax_scene(int count) {
  Scene s;
  s.name = "dem_relax_small";
  s.container.diameter = 0.022;
  s.container.height = 0.05;
  s.sizes.classes = {{2e-3, 1.0}};
  s.amount.count = count;
  s.particle_material = Material{"glass", 1e8, 0.23, 2500};
  s.wall_material = s.particle_material;
  s.seed = 7;
  return s;
}

// Mass-weighted mean height of the bed [m].
double centre_of_mass_z(const Packing& p) {
  double m = 0, mz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double w = std::pow(p.radii[i], 3);
    m += w;
    mz += w * p.centres(2, i);
  }
  return mz / m;
}

const Packing& drop_bed() {
  static const Packing bed = [] {
    const Scene scene = relax_scene(300);
    return drop_pack(scene, std::vector<double>(300, 1e-3)).packing;
  }();
  return bed;
}

}  // namespace

TEST_CASE("Relaxing a drop bed keeps every sphere inside and lowers (never raises) the bed", "[physics]") {
  const Scene scene = relax_scene(300);
  const Packing& bed = drop_bed();
  REQUIRE(bed.size() == 300);
  const DemResult r = dem_relax(scene, bed, 0.03, 1);
  REQUIRE(r.packing.size() == bed.size());
  CHECK(r.stats.steps > 0);
  CHECK(r.stats.physical_time_s <= 0.03 + r.stats.dt_s);
  CHECK(r.stats.physical_time_s >= std::min(0.03, 2 * scene.dem.settle_hold_time) - 2 * r.stats.dt_s);

  const WallSet walls = build_walls(scene);
  const double d = 2e-3;
  for (std::size_t i = 0; i < r.packing.size(); ++i) {
    const Vec3 x = r.packing.centres.col(i);
    INFO("sphere " << i << " at " << x.transpose());
    REQUIRE(std::hypot(x.x(), x.y()) < walls.radius - 1e-3 + 0.01 * d);
    REQUIRE(x.z() > 1e-3 - 0.01 * d);
    REQUIRE(admits(walls, x, 1e-3, 0.01 * d));
  }
  CHECK(r.stats.final_max_overlap_rel < 0.01);
  CHECK(r.stats.max_overlap_rel < 0.02);
  // Released at rest, the bed has no energy to give: its potential energy cannot rise.
  const double before = centre_of_mass_z(bed), after = centre_of_mass_z(r.packing);
  INFO("centre of mass " << before << " -> " << after << " m");
  CHECK(after <= before + 1e-3 * d);
  // Spheres do move (the Hertz contacts take up the load), so the run did something.
  CHECK((r.packing.centres - bed.centres).cwiseAbs().maxCoeff() > 0.0);
}

TEST_CASE("dem_relax with relax_time 0 returns the input unchanged; bad times are rejected", "[regression]") {
  const Scene scene = relax_scene(300);
  const Packing& bed = drop_bed();
  const DemResult r = dem_relax(scene, bed, 0.0, 2);
  CHECK(r.stats.steps == 0);
  CHECK(r.stats.physical_time_s == 0.0);
  REQUIRE(r.packing.size() == bed.size());
  CHECK(r.packing.centres == bed.centres);
  CHECK(r.packing.radii == bed.radii);
  CHECK(r.stats.final_max_overlap_rel < 1e-6);  // the drop bed itself is overlap-free
  CHECK_THROWS_AS(dem_relax(scene, bed, -0.01, 1), InputError);
  CHECK_THROWS_AS(dem_relax(scene, bed, std::nan(""), 1), InputError);
}

TEST_CASE("dem_relax is deterministic and the same for one and two threads", "[regression]") {
  const Scene scene = relax_scene(300);
  const Packing& bed = drop_bed();
  const DemResult one = dem_relax(scene, bed, 0.01, 1);
  for (int threads : {1, 2}) {
    const DemResult a = dem_relax(scene, bed, 0.01, threads);
    INFO("threads " << threads);
    CHECK(a.stats.steps == one.stats.steps);
    CHECK(a.packing.centres == one.packing.centres);
    CHECK(a.packing.radii == bed.radii);  // returned in the input order despite the re-sorted slots
  }
}

TEST_CASE("packbed --method drop+dem writes a report with the drop and the dem statistics", "[regression]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("packbed_drop_dem_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // small_b with a very short relaxation: this checks the plumbing, not the physics.
  std::ifstream in(std::string(PACKBED_SOURCE_DIR) + "/data/scenes/small_b.toml");
  std::stringstream scene_text;
  scene_text << in.rdbuf();
  std::ofstream(dir / "scene.toml") << scene_text.str() << "\n[dem]\nrelax_time = 0.002\n";
  const fs::path out = dir / "run";
  const std::string command = std::string("'") + PACKBED_BINARY + "' --method drop+dem --threads 1 --scene '" +
                              (dir / "scene.toml").string() + "' --out '" + out.string() + "' > '" +
                              (dir / "log.txt").string() + "' 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream report_file(out / "report.json");
  REQUIRE(report_file.good());
  const nlohmann::json report = nlohmann::json::parse(report_file);
  CHECK(report["method"] == "drop+dem");
  CHECK(report["particles"] == 1500);
  REQUIRE(report.contains("drop+dem"));
  CHECK(report["drop+dem"]["drop"]["placed"] == 1500);
  CHECK(report["drop+dem"]["dem"]["relax_time_s"] == 0.002);
  CHECK(report["drop+dem"]["dem"]["physical_time_s"].get<double>() == Approx(0.002).margin(1e-5));
  CHECK(report["scene"]["dem"]["relax_time"] == 0.002);
  fs::remove_all(dir);
}
