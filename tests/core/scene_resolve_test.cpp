#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/presets.hpp"
#include "core/scene_echo.hpp"
#include "core/scene_file.hpp"
#include "core/scene_resolve.hpp"
#include "packers/dem/dem_plan.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "core/size_distribution.hpp"

using namespace packbed;

namespace {

// Runs resolve and returns the InputError's key ("" if it did not throw).
std::string error_key(const Scene& s, std::string* message = nullptr) {
  try {
    resolve(s);
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.key();
  }
  return "";
}

}  // namespace

TEST_CASE("equidistant rule reproduces the gap/d column of the published insert table", "[unit]") {
  std::vector<double> published;  // D_over_d of data/reference/inserts_volumeless.csv, n = 0..7
  std::ifstream csv(std::string(PACKBED_SOURCE_DIR) + "/data/reference/inserts_volumeless.csv");
  REQUIRE(csv.good());
  std::string line;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string inserts, d_over_d;
    std::getline(row, inserts, ',');
    std::getline(row, d_over_d, ',');
    REQUIRE(std::stoi(inserts) == static_cast<int>(published.size()));
    published.push_back(std::stod(d_over_d));
  }
  REQUIRE(published.size() == 8);
  for (int n = 0; n < 8; ++n) {
    const double D = 0.120, d = 0.003;
    const std::vector<double> radii = equidistant_radii(D, n);
    REQUIRE(radii.size() == static_cast<std::size_t>(n));
    // Gap between adjacent walls: innermost diameter, tube-to-tube and last tube to outer wall.
    const double gap = insert_gap(D, n, 0.0);
    if (n > 0) CHECK(2 * radii[0] == Approx(gap));
    for (int k = 1; k < n; ++k) CHECK(radii[k] - radii[k - 1] == Approx(gap));
    if (n > 0) CHECK(D / 2 - radii.back() == Approx(gap));
    CHECK(gap / d == Approx(published[static_cast<std::size_t>(n)]).margin(0.006));  // table rounds to 2 decimals
  }
}

TEST_CASE("resolve fills heights, radii, angles and the count", "[unit]") {
  Scene s = preset_scene("g", 3, 8);
  const Scene r = resolve(s);
  CHECK(r.inserts.height == r.container.height);
  CHECK(r.plates.height == r.container.height);
  REQUIRE(r.inserts.radii.size() == 3);
  CHECK(r.inserts.radii[2] == Approx(5 * 0.120 / 7 / 2));
  REQUIRE(r.plates.angles.size() == 8);
  CHECK(r.plates.angles[2] == Approx(M_PI / 2));
  CHECK(*r.amount.count == 40000);
  CHECK(r.dem.dt > 0);
  CHECK(r.dem.dt == Approx(0.15 * rayleigh_time(r.particle_material, 1.25e-3)));
  CHECK(r.dem.insertion_z_max <= r.container.height);
  CHECK(r.dem.insertion_z_min < r.dem.insertion_z_max);

  // Resolving a resolved scene changes nothing.
  const Scene again = resolve(r);
  CHECK(again.inserts.radii == r.inserts.radii);
  CHECK(again.plates.angles == r.plates.angles);
  CHECK(*again.amount.count == *r.amount.count);
  CHECK(again.dem.dt == r.dem.dt);
  CHECK(again.dem.insertion_z_min == r.dem.insertion_z_min);
}

TEST_CASE("Rayleigh time of the glass set matches the hand value", "[unit]") {
  // G = 1e8 / (2 * 1.23); t = pi * 1.5e-3 * sqrt(2500 / G) / (0.1631 * 0.23 + 0.8766)
  const double G = 1e8 / 2.46;
  const double expected = M_PI * 1.5e-3 * std::sqrt(2500 / G) / (0.1631 * 0.23 + 0.8766);
  CHECK(rayleigh_time(preset_scene("a").particle_material, 1.5e-3) == Approx(expected).epsilon(1e-12));
}

TEST_CASE("particle count from mass and from fill height", "[unit]") {
  Scene s = preset_scene("a", 0);
  s.amount = ParticleAmount{};
  const double particle_mass = 2500 * M_PI * std::pow(3e-3, 3) / 6;
  s.amount.mass = 1000 * particle_mass;
  Scene r = resolve(s);
  CHECK(*r.amount.count == 1000);
  CHECK_FALSE(r.assumptions.empty());

  s.amount = ParticleAmount{};
  s.amount.fill_height = 0.05;
  r = resolve(s);
  const double expected = std::ceil(M_PI * 0.06 * 0.06 * 0.05 * 0.7 / (M_PI * std::pow(3e-3, 3) / 6));
  CHECK(*r.amount.count == static_cast<std::int64_t>(expected));
  bool noted = false;
  for (const Note& a : r.assumptions) noted |= a.text.find("fill height") != std::string::npos;
  CHECK(noted);

  s.amount.mass = 1.0;  // both mass and fill height
  CHECK(error_key(s) == "particles.mass");
}

TEST_CASE("validation names the key of each bad value", "[unit]") {
  const Scene base = preset_scene("b", 3);
  std::string message;
  Scene s = base;
  s.sizes.classes[1].diameter = -1e-3;
  CHECK(error_key(s) == "particles.sizes[1].diameter");
  s = base;
  s.sizes.classes[0].fraction = 0.2;
  CHECK(error_key(s, &message) == "particles.sizes");
  CHECK_THAT(message, Catch::Contains("sum to 1.1"));
  s = base;
  s.container.height = 0;
  CHECK(error_key(s) == "container.height");
  s = base;
  s.inserts.thickness = 0.02;
  CHECK(error_key(s, &message) == "inserts.thickness");
  CHECK_THAT(message, Catch::Contains("leaves no gap"));
  s = base;
  s.inserts.radii = {0.01, 0.03, 0.07};
  CHECK(error_key(s, &message) == "inserts.radii[2]");
  CHECK_THAT(message, Catch::Contains("outside the container"));
  s = base;
  s.inserts.count = -1;
  CHECK(error_key(s) == "inserts.count");
  for (double scale : {0.0, -0.5, 1.5}) {
    s = base;
    s.dem.stiffness_scale = scale;
    CHECK(error_key(s) == "dem.stiffness_scale");
  }
  s = base;
  s.rigid.settle_awake_fraction = 1.0;  // the whole bed awake would count as settled
  CHECK(error_key(s) == "rigid.settle_awake_fraction");
  s = base;
  s.rigid.sweeps_per_layer = -1.0;
  CHECK(error_key(s) == "rigid.sweeps_per_layer");
  s = base;
  s.plates.count = 200;
  s.plates.thickness = 2e-3;
  CHECK(error_key(s) == "plates.count");
  s.plates.count = 150;  // 2R sin(pi/150) = 2.51 mm > 2 mm: the plates fit, but no sector holds a sphere
  CHECK(error_key(s, &message) == "particles.sizes");
  CHECK_THAT(message, Catch::Contains("fits into no cell"));
  s = preset_scene("f", std::nullopt, 200);  // volume-less: sectors 1.9 mm wide at the wall, d >= 2.5 mm
  CHECK(error_key(s) == "plates.count");
  s = preset_scene("f", std::nullopt, 150);  // 2.51 mm arcs, but the sectors' inscribed circles are smaller
  CHECK(error_key(s, &message) == "particles.sizes");
  CHECK_THAT(message, Catch::Contains("widest cell"));
  CHECK(error_key(preset_scene("f", std::nullopt, 40)) == "");
  s = preset_scene("a", 20);  // gap 120/41 = 2.93 mm < 3 mm
  CHECK(error_key(s, &message) == "particles.sizes");
  CHECK_THAT(message, Catch::Contains("fits into no cell"));
  CHECK(error_key(preset_scene("a", 19)) == "");  // gap 3.08 mm
  s = base;
  s.particle_material.poisson_ratio = 0.5;
  CHECK(error_key(s) == "materials.particle.poisson_ratio");
  s = base;
  s.wall_material.density = 0;
  CHECK(error_key(s) == "materials.wall.density");
  s = base;
  s.particle_wall.friction = -0.1;
  CHECK(error_key(s) == "contact.particle_wall.friction");
  s = base;
  s.particle_particle.restitution = 0;
  CHECK(error_key(s) == "contact.particle_particle.restitution");
  s = base;
  s.amount.count = -5;
  CHECK(error_key(s) == "particles.count");
  s = base;
  s.inserts.height = 0.2;
  CHECK(error_key(s) == "inserts.height");
}

TEST_CASE("thick walls keep every gap at D/(2n+1) - t", "[unit]") {
  Scene s = preset_scene("d", 4);
  const Scene r = resolve(s);
  const double gap = 0.120 / 9 - 1e-3;
  CHECK(insert_gap(0.120, 4, 1e-3) == Approx(gap));
  for (std::size_t k = 1; k < r.inserts.radii.size(); ++k)
    CHECK((r.inserts.radii[k] - r.inserts.radii[k - 1]) - r.inserts.thickness == Approx(gap));
}

TEST_CASE("dem.stiffness_scale: read from the file, echoed only when set, and said as a dem warning", "[unit]") {
  Scene soft = preset_scene("b", 3);
  soft.dem.stiffness_scale = 0.1;
  const Scene resolved = resolve(soft);
  CHECK(to_json(resolved)["dem"]["stiffness_scale"] == 0.1);
  CHECK_FALSE(to_json(resolve(preset_scene("b", 3)))["dem"].contains("stiffness_scale"));  // old echoes stay equal
  bool said = false;
  for (const Note& w : resolved.warnings) said = said || (w.text.find("dem.stiffness_scale = 0.1") != std::string::npos &&
                                                          w.methods == std::vector<std::string>{"dem"});
  CHECK(said);
  // The TOML echo reads back to the same scene.
  std::istringstream echo(to_toml(resolved));
  CHECK(to_json(resolve(parse_scene_toml(echo.str(), "echo.toml")))["dem"]["stiffness_scale"] == 0.1);
}
