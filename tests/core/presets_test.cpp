#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/presets.hpp"
#include "core/scene_echo.hpp"
#include "core/scene_file.hpp"
#include "packers/resolve/scene_resolution.hpp"

using namespace packbed;

namespace {

std::string preset_path(const std::string& name) {
  return std::string(PACKBED_SOURCE_DIR) + "/data/presets/" + name + ".toml";
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// PACKBED_WRITE_PRESETS=1 tests_core "[presets]" regenerates data/presets/ from the code.
TEST_CASE("data/presets files equal the built-in presets", "[unit][presets]") {
  for (const std::string& name : preset_names()) {
    INFO(name);
    const std::string text = to_toml(preset_scene(name));
    if (std::getenv("PACKBED_WRITE_PRESETS")) std::ofstream(preset_path(name)) << text;
    CHECK(read(preset_path(name)) == text);
    const Scene from_file = load_scene_file(preset_path(name));
    CHECK(to_toml(resolve(from_file)) == to_toml(resolve(preset_scene(name))));
  }
}

TEST_CASE("presets follow the paper's systems", "[unit]") {
  const Scene a = preset_scene("a", 5), b = preset_scene("b"), c = preset_scene("c");
  CHECK(a.inserts.count == 5);
  CHECK(a.sizes.classes.size() == 1);
  CHECK(a.sizes.classes[0].diameter == 3e-3);
  CHECK(b.inserts.count == 3);
  CHECK(b.sizes.classes.size() == 5);
  CHECK(c.particle_wall.friction == 0.9);
  CHECK(c.particle_particle.friction == 0.19);
  CHECK(preset_scene("d").inserts.thickness == 1e-3);
  CHECK(preset_scene("e").sizes.classes.size() == 5);
  const Scene f = preset_scene("f", std::nullopt, 16);
  CHECK(f.plates.count == 16);
  CHECK(f.inserts.count == 0);
  const Scene g = preset_scene("g");
  CHECK(g.inserts.count == 3);
  CHECK(g.plates.count == 8);
  for (const std::string& name : preset_names()) CHECK(*preset_scene(name).amount.count == 40000);
  CHECK(to_toml(preset_scene("default")).find("name = \"default\"") != std::string::npos);
  CHECK(preset_scene("g", 6, 16).name == "g (6 inserts, 16 plates)");
  CHECK(preset_scene("b").name == "b");
}

TEST_CASE("preset misuse is an input error", "[unit]") {
  CHECK_THROWS_WITH(preset_scene("h"), Catch::Contains("a, b, c, d, e, f, g, default"));
  CHECK_THROWS_AS(preset_scene("f", 3), InputError);
  CHECK_THROWS_AS(preset_scene("b", std::nullopt, 4), InputError);
  CHECK_THROWS_AS(preset_scene("a", -1), InputError);
}
