#include <catch2/catch.hpp>
#include <fstream>

#include "core/input_error.hpp"
#include "core/presets.hpp"
#include "core/scene_echo.hpp"
#include "core/scene_file.hpp"
#include "packers/resolve/scene_resolution.hpp"

using namespace packbed;

namespace {

// Scenes compared on everything the user can set: the JSON echo without resolution's notes.
nlohmann::json inputs(const Scene& s) {
  nlohmann::json j = to_json(s);
  j.erase("assumptions");
  j.erase("warnings");
  return j;
}

std::string error_of(const std::string& toml) {
  try {
    parse_scene_toml(toml, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("load -> echo -> load gives the same scene for every preset", "[unit]") {
  for (const std::string& name : preset_names()) {
    INFO(name);
    const Scene resolved = resolve(preset_scene(name));
    const std::string text = to_toml(resolved);
    const Scene reloaded = parse_scene_toml(text, "echo.toml");
    CHECK(inputs(reloaded) == inputs(resolved));
    const Scene reresolved = resolve(reloaded);
    CHECK(inputs(reresolved) == inputs(resolved));
    // Field-by-field spot checks, independent of the JSON writer.
    CHECK(reloaded.inserts.radii == resolved.inserts.radii);
    CHECK(reloaded.plates.angles == resolved.plates.angles);
    CHECK(reloaded.dem.dt == resolved.dem.dt);
    CHECK(reloaded.sizes.classes.size() == resolved.sizes.classes.size());
    CHECK(reloaded.particle_wall.friction == resolved.particle_wall.friction);
  }
}

TEST_CASE("a scene in millimetres reads as metres", "[unit]") {
  const Scene s = parse_scene_toml(R"(
units = "mm"
seed = 7
[container]
diameter = 45
height = 100
[inserts]
count = 1
thickness = 1
[particles]
basis = "number"
sizes = [{diameter = 3, fraction = 0.5}, {diameter = 4, fraction = 0.5}]
fill_height = 30
[materials.particle]
material = "polypropylene"
[contact.particle_wall]
friction = 0.9
)",
                                   "mm.toml");
  CHECK(s.container.diameter == Approx(0.045));
  CHECK(s.container.height == Approx(0.100));
  CHECK(s.inserts.thickness == Approx(0.001));
  CHECK(s.sizes.classes[1].diameter == Approx(0.004));
  CHECK(s.sizes.basis == SizeDistribution::Basis::number);
  CHECK(*s.amount.fill_height == Approx(0.030));
  CHECK_FALSE(s.amount.count);
  CHECK(s.particle_material.name == "polypropylene");
  CHECK(s.particle_material.poisson_ratio == 0.42);
  CHECK(s.particle_material.density == 946);
  CHECK(s.wall_material.name == "glass");
  CHECK(s.particle_wall.friction == 0.9);
  CHECK(s.seed == 7);
  // And the round trip holds for it too (echo is in metres).
  const Scene r = resolve(s);
  CHECK(inputs(resolve(parse_scene_toml(to_toml(r), "echo.toml"))) == inputs(r));
}

TEST_CASE("unknown keys are named in full with a suggestion", "[unit]") {
  CHECK_THAT(error_of("[container]\ndiamter = 0.1\n"),
             Catch::Contains("container.diamter") && Catch::Contains("did you mean 'diameter'?") &&
                 Catch::Contains("test.toml:2"));
  CHECK_THAT(error_of("[particles]\nsizes = [{diameter = 0.003, fractoin = 1.0}]\n"),
             Catch::Contains("particles.sizes[0].fractoin") && Catch::Contains("did you mean 'fraction'?"));
  CHECK_THAT(error_of("[materials.wal]\ndensity = 1.0\n"),
             Catch::Contains("materials.wal") && Catch::Contains("did you mean 'wall'?"));
  // Nothing close: no suggestion.
  const std::string far = error_of("zzzzzzzzzz = 1\n");
  CHECK_THAT(far, Catch::Contains("zzzzzzzzzz: unknown key"));
  CHECK_THAT(far, !Catch::Contains("did you mean"));
}

TEST_CASE("syntax, type and choice errors", "[unit]") {
  CHECK_THAT(error_of("[container]\ndiameter = 0.1\nheight = = 3\n"), Catch::Contains("line 3"));
  CHECK_THAT(error_of("[container]\ndiameter = \"wide\"\n"),
             Catch::Contains("container.diameter") && Catch::Contains("expected a number"));
  CHECK_THAT(error_of("[inserts]\ncount = 2.5\n"), Catch::Contains("inserts.count: expected an integer"));
  CHECK_THAT(error_of("units = \"inch\"\n"), Catch::Contains("units") && Catch::Contains("'mm'"));
  CHECK_THAT(error_of("[materials.particle]\nmaterial = \"steel\"\n"),
             Catch::Contains("materials.particle.material") && Catch::Contains("glass, polypropylene"));
  CHECK_THAT(error_of("seed = -1\n"), Catch::Contains("seed: must not be negative"));
}

TEST_CASE("drop.release_height of older files is accepted, has no effect and says so", "[unit]") {
  const std::string current = to_toml(preset_scene("b"));
  std::string old_file = current;
  const std::string anchor = "max_redrops = 20\n";
  REQUIRE(old_file.find(anchor) != std::string::npos);
  old_file.replace(old_file.find(anchor), anchor.size(), anchor + "release_height = 0.01\n");
  const Scene raw = parse_scene_toml(old_file, "old.toml");
  CHECK(raw.drop.release_height_given);
  const Scene resolved = resolve(raw), without = resolve(parse_scene_toml(current, "new.toml"));
  CHECK_FALSE(without.drop.release_height_given);
  // The same scene as without the key, one warning more, and the echo no longer has it.
  CHECK(inputs(resolved) == inputs(without));
  REQUIRE(resolved.warnings.size() == without.warnings.size() + 1);
  bool warned = false;
  for (const Note& w : resolved.warnings) warned |= w.text.find("drop.release_height has no effect") != std::string::npos;
  CHECK(warned);
  CHECK_THAT(current, !Catch::Contains("release_height"));
  // Still read as a length.
  CHECK_THAT(error_of("[drop]\nrelease_height = \"high\"\n"), Catch::Contains("drop.release_height"));
}

TEST_CASE("unreadable scene file names the path", "[unit]") {
  const std::string path = "/nonexistent/dir/scene.toml";
  try {
    load_scene_file(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.key() == path);
  }
}

TEST_CASE("edit distance", "[unit]") {
  CHECK(edit_distance("diamter", "diameter") == 1);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("format_double reads back exactly", "[unit]") {
  for (double v : {0.1, 1.0 / 3, 1e8, 0.12, 5.053459824511803e-06, 0.0, -2.5, 40000.0}) {
    const std::string s = format_double(v);
    CHECK(std::stod(s) == v);
    CHECK(s.find_first_of(".e") != std::string::npos);
  }
}

TEST_CASE("every field survives echo and reload", "[unit]") {
  // Non-default values everywhere, so a field the parser or the echo forgets shows up as a difference.
  Scene s;
  s.name = "every \"field\"";
  s.seed = 123456789012345ULL;
  s.container = {0.05, 0.2};
  s.inserts.count = 2;
  s.inserts.thickness = 5e-4;
  s.inserts.height = 0.1;
  s.inserts.radii = {0.006, 0.015};
  s.plates.count = 3;
  s.plates.thickness = 1e-3;
  s.plates.inner_radius = 2e-3;
  s.plates.height = 0.12;
  s.plates.angles = {0.1, 2.0, 4.0};
  s.sizes = {SizeDistribution::Basis::number, {{1e-3, 0.25}, {2e-3, 0.75}}};
  s.amount.count = 123;
  s.amount.fill_height = 0.04;
  s.amount.assumed_porosity = 0.33;
  s.particle_material = {"custom", 2e9, 0.3, 1200};
  s.wall_material = {"steel-ish", 2e11, 0.29, 7800};
  s.particle_particle = {0.4, 0.8};
  s.wall_material.name = "wall";
  s.particle_wall = {0.6, 0.7};
  DemParameters& d = s.dem;
  d = {1e-6, 0.1, DemParameters::Pouring::cloud, 5e4, 0.05, 0.09, 0.3, 2e-9, 0.02, 0.05, 2.0, 1e-4, 9.0};
  s.drop = {3e-9, 500, 7};
  s.analysis = {AnalysisParameters::PorosityMethod::mc, 0.02, 3, 12345, 1e-4, false};

  const Scene back = parse_scene_toml(to_toml(s), "all.toml");
  CHECK(inputs(back) == inputs(s));
  CHECK(back.name == s.name);
  CHECK(back.seed == s.seed);
  CHECK(back.dem.pouring == DemParameters::Pouring::cloud);
  CHECK(back.dem.settle_hold_time == 0.05);
  CHECK(back.analysis.exclude_inaccessible == false);
  CHECK(back.plates.angles == s.plates.angles);
  CHECK(*back.amount.count == 123);
  CHECK(*back.amount.fill_height == 0.04);
  CHECK_FALSE(back.amount.mass);

  const nlohmann::json j = to_json(s);
  CHECK(j["inserts"]["radii"].size() == 2);
  CHECK(j["particles"]["count"] == 123);
  CHECK(j["particles"]["mass"].is_null());
  CHECK(j["materials"]["wall"]["youngs_modulus"] == 2e11);
  CHECK(j["dem"]["pouring"] == "cloud");
}
