// The real `packbed` binary on bad input: one clear error naming the key, exit code 2, no output.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/scene_file.hpp"
#include "run_packbed.hpp"

using Catch::Contains;
namespace fs = std::filesystem;

namespace {

using Run = packbed::testing::BinaryRun;
using packbed::testing::slurp;

fs::path scratch() { return packbed::testing::scratch_dir(); }

Run run(const std::string& args) { return packbed::testing::run_packbed(args); }

std::string scene_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

// Runs `packbed check ARGS --out DIR` expecting the input error: exit 2, one line naming `key`, no DIR.
Run expect_input_error(const std::string& args, const std::string& key) {
  const fs::path out_dir = scratch() / "must_not_exist";
  fs::remove_all(out_dir);
  const Run r = run("check " + args + " --out '" + out_dir.string() + "'");
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::StartsWith("packbed: error: ") && Contains(key));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
  CHECK_FALSE(fs::exists(out_dir));
  return r;
}

// The echo without its "# assumed:" lines: on reload nothing is assumed any more, every value is given.
std::string without_notes(const std::string& toml) {
  std::istringstream in(toml);
  std::string line, kept;
  while (std::getline(in, line))
    if (line.rfind("# assumed:", 0) != 0) kept += line + "\n";
  return kept;
}

}  // namespace

TEST_CASE("check: unknown key, with did-you-mean", "[unit]") {
  const std::string f = scene_file("typo.toml", "[particles]\ndiameter = 0.003\n[container]\ndiamter = 0.1\n");
  const Run r = expect_input_error("--scene '" + f + "'", "container.diamter");
  CHECK_THAT(r.err, Contains("did you mean 'diameter'?"));
}

TEST_CASE("check: negative particle size", "[unit]") {
  expect_input_error("--preset a --particle-diameter=-0.003", "particles.sizes[0].diameter");
  const std::string f = scene_file("neg.toml", "[particles]\nsizes = [{diameter = 0.003, fraction = 0.5},"
                                               " {diameter = -0.002, fraction = 0.5}]\n");
  expect_input_error("--scene '" + f + "'", "particles.sizes[1].diameter");
}

TEST_CASE("check: wall thickness not below the gap", "[unit]") {
  const Run r = expect_input_error("--preset d --inserts 7 --wall-thickness 0.01", "inserts.thickness");
  CHECK_THAT(r.err, Contains("leaves no gap"));
}

TEST_CASE("check: inserts outside the container", "[unit]") {
  const std::string f = scene_file("outside.toml", "[particles]\ndiameter = 0.003\n"
                                                   "[inserts]\ncount = 2\nradii = [0.02, 0.065]\n");
  const Run r = expect_input_error("--scene '" + f + "'", "inserts.radii[1]");
  CHECK_THAT(r.err, Contains("outside the container"));
}

TEST_CASE("check: more plates than fit", "[unit]") {
  expect_input_error("--preset f --plates 200 --wall-thickness 0.002", "plates.count");
}

TEST_CASE("check: particle larger than every cell", "[unit]") {
  // Every particle wider than the gaps (caught in resolve) ...
  const Run r = expect_input_error("--preset a --inserts 7 --particle-diameter 0.01", "particles.sizes");
  CHECK_THAT(r.err, Contains("fits into no cell"));
  // ... and only the largest class (3.5 mm) wider than the 3.43 mm gaps (the region-cell check).
  const Run largest = expect_input_error("--preset b --inserts 17", "particles.sizes");
  CHECK_THAT(largest.err, Contains("diameter 0.0035 m fits into no cell"));
  // Some cells too narrow but others fine: a warning naming them, and success.
  const Run ok = run("check --preset g --inserts 6 --plates 16");
  CHECK(ok.code == 0);
  CHECK_THAT(ok.err, Contains("warning") && Contains("annulus 1 / sector 1"));
}

TEST_CASE("check: mass fractions that do not sum to 1", "[unit]") {
  const std::string f = scene_file("fractions.toml", "[particles]\nsizes = [{diameter = 0.003, fraction = 0.5},"
                                                     " {diameter = 0.002, fraction = 0.4}]\n");
  const Run r = expect_input_error("--scene '" + f + "'", "particles.sizes");
  CHECK_THAT(r.err, Contains("sum to 0.9"));
}

TEST_CASE("check: unreadable scene file", "[unit]") {
  expect_input_error("--scene /nonexistent/scene.toml", "/nonexistent/scene.toml");
  expect_input_error("--scene '" + scratch().string() + "'", "cannot read scene file");
}

TEST_CASE("check: bad option values and unknown presets", "[unit]") {
  expect_input_error("--preset z", "unknown preset 'z'");
  expect_input_error("--inserts many", "--inserts");
  expect_input_error("--material steel", "--material");
}

TEST_CASE("check echoes a re-loadable resolved scene and writes it with --out", "[unit]") {
  const fs::path out_dir = scratch() / "echo";
  fs::remove_all(out_dir);
  const Run a = run("check --preset b --seed 5 --out '" + out_dir.string() + "'");
  REQUIRE(a.code == 0);
  CHECK_THAT(a.out, Contains("seed = 5") && Contains("radii = ["));
  CHECK(slurp(out_dir / "scene.toml") == a.out);
  CHECK(fs::exists(out_dir / "scene.json"));
  // The echo reloads to itself, and the preset file is the preset.
  const Run b = run("check --scene '" + (out_dir / "scene.toml").string() + "'");
  REQUIRE(b.code == 0);
  CHECK(a.out.find("# assumed:") != std::string::npos);
  CHECK(without_notes(b.out) == without_notes(a.out));
  const Run file = run(std::string("check --scene '") + PACKBED_SOURCE_DIR + "/data/presets/b.toml'");
  const Run preset = run("check --preset b");
  CHECK(file.code == 0);
  CHECK(file.out == preset.out);
  const Run json = run("check --preset g --json");
  REQUIRE(json.code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  CHECK(j["inserts"]["radii"].size() == 3);
  CHECK(j["plates"]["angles"].size() == 8);
  CHECK(j["particles"]["count"] == 40000);
  // The plan: 4 annuli x 8 sectors; the cells' free areas add up to the free area.
  REQUIRE(j["plan"]["cells"].size() == 32);
  double area = 0;
  for (const auto& c : j["plan"]["cells"]) area += c["free_area_m2"].get<double>();
  CHECK(area == Approx(j["plan"]["free_area_m2"].get<double>()).epsilon(1e-12));
  CHECK(j["plan"]["expected_bed_height_m"].get<double>() > 0.05);
  CHECK(j["plan"]["expected_bed_height_m"].get<double>() < 0.15);
  fs::remove_all(out_dir);
}

TEST_CASE("command-line overrides reach the resolved scene", "[unit]") {
  const Run r = run("check --preset b --inserts 2 --particles 60000 --fill-height 0.05 --material polypropylene "
                    "--friction 0.11 --wall-friction 0.5 --wall-thickness 0.001 --container-diameter 0.1 --seed 9 "
                    "--particle-diameter 0.002 --dem-sleeping");
  REQUIRE(r.code == 0);
  const packbed::Scene s = packbed::parse_scene_toml(r.out, "stdout");
  CHECK(s.seed == 9);
  CHECK(s.container.diameter == 0.1);
  CHECK(s.inserts.count == 2);
  CHECK(s.inserts.thickness == 0.001);
  CHECK(s.inserts.radii[1] == Approx(3 * 0.1 / 5 / 2));  // re-derived for the new diameter
  CHECK(s.sizes.classes.size() == 1);
  CHECK(s.sizes.classes[0].diameter == 0.002);
  CHECK(*s.amount.count == 60000);  // a cap together with the fill height
  CHECK(*s.amount.fill_height == 0.05);
  CHECK(s.particle_material.name == "polypropylene");
  CHECK(s.wall_material.poisson_ratio == 0.42);
  CHECK(s.particle_particle.friction == 0.11);  // --friction after --material
  CHECK(s.particle_wall.friction == 0.5);
  CHECK(s.particle_wall.restitution == 0.66);
  CHECK(s.dem.sleeping);
  CHECK(s.dem.sleep_speed == Approx(0.1 * s.dem.settle_max_velocity));  // resolved
  CHECK_FALSE(packbed::parse_scene_toml(run("check --preset b").out, "stdout").dem.sleeping);
}

TEST_CASE("check --method prints only the notes that concern that packer", "[unit]") {
  const Run all = run("check --preset b");
  const Run drop = run("check --preset b --method drop");
  const Run dem = run("check --preset b --method dem");
  REQUIRE(all.code == 0);
  REQUIRE(drop.code == 0);
  REQUIRE(dem.code == 0);
  CHECK_THAT(all.err, Contains("dem.dt ="));
  CHECK_THAT(dem.err, Contains("dem.dt ="));
  CHECK_THAT(drop.err, !Contains("dem.dt ="));  // a DEM-only assumption
  CHECK(drop.out == all.out);                    // the scene itself is the same
  CHECK(run("check --preset b --method nonsense").code == 2);
}
