// The LIGGGHTS bridge: deck contents, STL meshes, insertion cells; running it needs LIGGGHTS ([slow]).
#include <catch2/catch.hpp>

#include "packers/resolve/scene_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "core/input_error.hpp"
#include "core/presets.hpp"
#include "core/scene_resolve.hpp"
#include "core/size_distribution.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/liggghts_deck.hpp"
#include "tests/scratch_dir.hpp"

using namespace packbed;

namespace {

Scene deck_scene(double thickness, DemParameters::Pouring pouring) {
  Scene s;
  s.name = "deck_test";
  s.container.diameter = 0.030;
  s.container.height = 0.06;
  s.inserts.count = 1;
  s.inserts.thickness = thickness;
  s.inserts.height = 0.06;
  s.inserts.radii = {0.0075};
  s.plates.count = 2;
  s.plates.thickness = thickness;
  s.plates.height = 0.03;
  s.plates.angles = {0.0, M_PI};
  s.sizes.classes = {{2e-3, 1.0}};
  s.amount.count = 200;
  s.particle_wall.friction = 0.9;
  s.dem.pouring = pouring;
  s.dem.insertion_rate = 10000;
  s.dem.max_time = 0.03;
  return resolve(s);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_dir(const std::string& name) {
  const auto dir = packbed::testing::scratch_dir("packbed_deck") / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

// The words of the deck line that starts with `fix <name> `, or none.
std::vector<std::string> fix_line(const std::string& deck, const std::string& name) {
  std::istringstream lines(deck);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (w.size() > 2 && w[0] == "fix" && w[1] == name) return w;
  }
  return {};
}

// The radius of the deck's primitive zcylinder `fix <name> ... zcylinder R 0.0 0.0`.
double primitive_radius(const std::string& deck, const std::string& name) {
  const std::vector<std::string> w = fix_line(deck, name);
  const auto at = std::find(w.begin(), w.end(), "zcylinder");
  REQUIRE(at != w.end());
  REQUIRE(at + 1 != w.end());
  return std::stod(*(at + 1));
}

// Extent of an STL mesh in a frame turned by `angle` about the z axis: u along, v across, rho the
// distance from the axis, z.
struct MeshExtent {
  double rho_min = INFINITY, rho_max = 0, u_min = INFINITY, u_max = -INFINITY, v_max = 0, z_max = -INFINITY;
};
MeshExtent mesh_extent(const std::string& path, double angle = 0.0) {
  std::istringstream in(slurp(path));
  MeshExtent e;
  int vertices = 0;
  for (std::string word; in >> word;) {
    if (word != "vertex") continue;
    double x, y, z;
    in >> x >> y >> z;
    ++vertices;
    const double u = x * std::cos(angle) + y * std::sin(angle), v = -x * std::sin(angle) + y * std::cos(angle);
    e.rho_min = std::min(e.rho_min, std::hypot(x, y));
    e.rho_max = std::max(e.rho_max, std::hypot(x, y));
    e.u_min = std::min(e.u_min, u);
    e.u_max = std::max(e.u_max, u);
    e.v_max = std::max(e.v_max, std::abs(v));
    e.z_max = std::max(e.z_max, z);
  }
  REQUIRE(vertices > 0);
  return e;
}

}  // namespace

TEST_CASE("LIGGGHTS deck: materials, walls, meshes, insertion and dump", "[unit]") {
  const std::string dir = fresh_dir("unit");
  write_liggghts_deck(deck_scene(0.0, DemParameters::Pouring::rain), std::vector<double>(200, 1e-3), dir);
  const std::string deck = slurp(dir + "/in.packbed");
  CHECK(deck.find("atom_style granular") != std::string::npos);
  CHECK(deck.find("pair_style gran model hertz tangential history limitForce on") != std::string::npos);
  // Wall friction differs from particle friction through the second atom type.
  CHECK(deck.find("coefficientFriction peratomtypepair 2 0.19 0.9 0.9 0.9") != std::string::npos);
  // Full-height volume-less tube as a two-sided primitive; plates (shorter) as meshes.
  CHECK(deck.find("primitive type 2 zcylinder 0.0075 0.0 0.0 limitForce on") != std::string::npos);
  CHECK(deck.find("mesh n_meshes 2 meshes plate1 plate2") != std::string::npos);
  CHECK(std::filesystem::exists(dir + "/plate1.stl"));
  CHECK_FALSE(std::filesystem::exists(dir + "/tube1.stl"));
  CHECK(deck.find("insert/rate/region") != std::string::npos);
  CHECK(deck.find("region r16 union 4") != std::string::npos);  // 2 annuli x 2 sectors
  CHECK(deck.find("write_dump all custom packing.dump id type x y z radius") != std::string::npos);
  // Plates start off the axis.
  const std::string stl = slurp(dir + "/plate1.stl");
  CHECK(stl.find("vertex 0.0005 0 0") != std::string::npos);
}

TEST_CASE("LIGGGHTS deck: every random seed is a distinct prime above 10000", "[unit]") {
  // LIGGGHTS aborts on any other seed; a polydisperse pool needs one template seed per class.
  Scene scene = deck_scene(0.0, DemParameters::Pouring::rain);
  scene.sizes.classes = {{2e-3, 0.1}, {2.2e-3, 0.2}, {2.4e-3, 0.4}, {2.6e-3, 0.2}, {2.8e-3, 0.05}, {3e-3, 0.03},
                         {3.2e-3, 0.02}};
  std::vector<double> radii;
  for (const SizeClass& c : scene.sizes.classes) radii.insert(radii.end(), 30, c.diameter / 2);
  const std::string dir = fresh_dir("seeds");
  write_liggghts_deck(scene, radii, dir);
  std::istringstream deck(slurp(dir + "/in.packbed"));
  std::vector<long> seeds;
  for (std::string line; std::getline(deck, line);) {
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      if (w[k] == "particletemplate/sphere" || w[k] == "particledistribution/discrete" || w[k] == "seed")
        seeds.push_back(std::stol(w[k + 1]));
  }
  REQUIRE(seeds.size() == 3 * 7);  // per size class: a template, a distribution and an insertion
  for (long n : seeds) {
    INFO(n);
    CHECK(n > 10000);
    bool prime = n % 2 != 0;
    for (long f = 3; prime && f * f <= n; f += 2) prime = n % f != 0;
    CHECK(prime);
  }
  std::sort(seeds.begin(), seeds.end());
  CHECK(std::adjacent_find(seeds.begin(), seeds.end()) == seeds.end());
}

namespace {

// Every line of the deck that starts with `fix NAME all insert/...`, as words.
std::vector<std::vector<std::string>> insert_fixes(const std::string& deck) {
  std::vector<std::vector<std::string>> fixes;
  std::istringstream lines(deck);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (w.size() > 3 && w[0] == "fix" && w[3].rfind("insert/", 0) == 0) fixes.push_back(w);
  }
  return fixes;
}

std::string word_after(const std::vector<std::string>& w, const std::string& key) {
  const auto at = std::find(w.begin(), w.end(), key);
  REQUIRE(at != w.end());
  REQUIRE(at + 1 != w.end());
  return *(at + 1);
}

// The radius of the first `side in` cylinder region written after `from` in the deck: the outer
// face of the first cell of an insertion region.
double first_outer_cylinder(const std::string& deck, std::size_t from) {
  const std::size_t at = deck.find("side in", from);
  REQUIRE(at != std::string::npos);
  const std::size_t line = deck.rfind("region ", at);
  std::istringstream words(deck.substr(line, at - line));
  std::vector<std::string> w{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
  REQUIRE(w.size() >= 9);
  REQUIRE(w[2] == "cylinder");
  return std::stod(w[6]);
}

}  // namespace

TEST_CASE("LIGGGHTS deck: per-size insertion keeps each class clear by its own radius, largest first", "[unit]") {
  // As packbed inserts: a small sphere may start nearer a wall than a large one. Largest first so
  // that LIGGGHTS' overlap check sees every sphere inserted before in the same step.
  Scene scene = deck_scene(0.0, DemParameters::Pouring::rain);
  scene.sizes.classes = {{2e-3, 0.5}, {3e-3, 0.5}};
  std::vector<double> radii(300, 1e-3);
  std::fill(radii.begin(), radii.begin() + 100, 1.5e-3);  // 100 large, 200 small
  const WallSet walls = build_walls(scene);
  const std::string dir = fresh_dir("per_size");
  write_liggghts_deck(scene, radii, dir);
  const std::string deck = slurp(dir + "/in.packbed");
  const auto fixes = insert_fixes(deck);
  REQUIRE(fixes.size() == 2);
  CHECK(fixes[0][1] == "ins1");
  CHECK(word_after(fixes[0], "nparticles") == "100");
  CHECK(word_after(fixes[1], "nparticles") == "200");
  CHECK(std::stod(word_after(fixes[0], "particlerate")) + std::stod(word_after(fixes[1], "particlerate")) ==
        Approx(scene.dem.insertion_rate).epsilon(1e-9));
  // Each insertion's region: the first cell (inside the tube) ends that radius short of the tube.
  const double tube = std::get<Tube>(walls.walls[2]).r_outer;
  CHECK(first_outer_cylinder(deck, deck.find("fix pdd1")) == Approx(tube - 1.5e-3).epsilon(1e-9));
  CHECK(first_outer_cylinder(deck, deck.find("fix pdd2")) == Approx(tube - 1e-3).epsilon(1e-9));

  const std::string old_dir = fresh_dir("largest");
  write_liggghts_deck(scene, radii, old_dir, LiggghtsInsertion::largest);
  const std::string old_deck = slurp(old_dir + "/in.packbed");
  const auto old_fixes = insert_fixes(old_deck);
  REQUIRE(old_fixes.size() == 1);
  CHECK(word_after(old_fixes[0], "nparticles") == "300");
  CHECK(first_outer_cylinder(old_deck, old_deck.find("fix pdd1")) == Approx(tube - 1.5e-3).epsilon(1e-9));

  // A cloud's insert/pack counts every sphere in its region: per-size is refused, largest is its default.
  scene.dem.pouring = DemParameters::Pouring::cloud;
  CHECK(default_liggghts_insertion(scene) == LiggghtsInsertion::largest);
  CHECK_THROWS_AS(write_liggghts_deck(scene, radii, fresh_dir("cloud"), LiggghtsInsertion::per_size), InputError);
}

TEST_CASE("LIGGGHTS deck: the scene's seed chooses the deck's seeds", "[unit]") {
  // Seeds s, s+1, ... must be different pours (an ensemble); one seed, one deck.
  Scene scene = deck_scene(0.0, DemParameters::Pouring::rain);
  auto deck_for = [&](std::uint64_t seed, const std::string& name) {
    scene.seed = seed;
    const std::string dir = fresh_dir(name);
    write_liggghts_deck(scene, std::vector<double>(200, 1e-3), dir);
    std::string deck = slurp(dir + "/in.packbed");
    return deck.substr(deck.find('\n'));  // the first line names the seed
  };
  const std::string one = deck_for(1, "seed1"), again = deck_for(1, "seed1_again"), two = deck_for(2, "seed2");
  CHECK(one == again);
  CHECK(one != two);
  CHECK(word_after(insert_fixes(one)[0], "seed") != word_after(insert_fixes(two)[0], "seed"));
}

TEST_CASE("LIGGGHTS deck: thick walls become closed meshes", "[unit]") {
  const std::string dir = fresh_dir("thick");
  write_liggghts_deck(deck_scene(1e-3, DemParameters::Pouring::cloud), std::vector<double>(200, 1e-3), dir);
  const std::string deck = slurp(dir + "/in.packbed");
  CHECK(deck.find("mesh n_meshes 3 meshes tube1 plate1 plate2") != std::string::npos);
  CHECK(deck.find("insert/pack") != std::string::npos);
  const std::string tube = slurp(dir + "/tube1.stl");
  std::size_t facets = 0;
  for (std::size_t p = tube.find("facet normal"); p != std::string::npos; p = tube.find("facet normal", p + 1)) ++facets;
  CHECK(facets % 6 == 0);  // inner face, outer face and top ring: two triangles each per segment
  CHECK(facets >= 6 * 48);
}

TEST_CASE("LIGGGHTS runs the exported deck of a tiny scene", "[slow]") {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0) {
    WARN("liggghts not installed; skipped");
    return;
  }
  const std::string dir = fresh_dir("run");
  write_liggghts_deck(deck_scene(1e-3, DemParameters::Pouring::cloud), std::vector<double>(200, 1e-3), dir);
  const int rc = std::system(("cd " + dir + " && liggghts -in in.packbed > log.txt 2>&1").c_str());
  REQUIRE(rc == 0);
  const std::string dump = slurp(dir + "/packing.dump");
  CHECK(dump.find("ITEM: NUMBER OF ATOMS\n200\n") != std::string::npos);
  CHECK(slurp(dir + "/log.txt").find("ERROR") == std::string::npos);

  // A rain of two sizes inserted per size, all in the first batch: LIGGGHTS accepts the deck and
  // every sphere stays in the box.
  Scene rain = deck_scene(0.0, DemParameters::Pouring::rain);
  rain.sizes.classes = {{2e-3, 0.5}, {3e-3, 0.5}};
  std::vector<double> radii(300, 1e-3);
  std::fill(radii.begin(), radii.begin() + 100, 1.5e-3);
  const std::string rain_dir = fresh_dir("run_rain");
  write_liggghts_deck(rain, radii, rain_dir);
  REQUIRE(std::system(("cd " + rain_dir + " && liggghts -in in.packbed > log.txt 2>&1").c_str()) == 0);
  CHECK(slurp(rain_dir + "/packing.dump").find("ITEM: NUMBER OF ATOMS\n300\n") != std::string::npos);
}

TEST_CASE("LIGGGHTS deck models the container packbed packs, for every preset", "[unit]") {
  // The outer wall at the geometry layer's outer face (D/2 - t/2 with thick inserts: presets d and
  // e), tubes at their faces, plates from their inner end (0.5 mm off the axis at least) to the outer
  // face, every wall as high as the wall set says.
  const double kPlateAxisGap = 0.5e-3, rel = 1e-8;  // the deck prints ten significant digits
  for (const std::string name : {"a", "b", "c", "d", "e", "f", "g"}) {
    INFO("preset " << name);
    const Scene scene = resolve(preset_scene(name));
    const WallSet walls = build_walls(scene);
    const std::string dir = fresh_dir("preset_" + name);
    write_liggghts_deck(scene, draw_radii(scene), dir);
    const std::string deck = slurp(dir + "/in.packbed");
    CHECK(primitive_radius(deck, "outer") == Approx(walls.radius).epsilon(rel));
    int tube = 0, plate = 0;
    for (const Wall& w : walls.walls) {
      if (const Tube* t = std::get_if<Tube>(&w)) {
        const std::string id = "tube" + std::to_string(++tube);
        INFO(id);
        if (std::filesystem::exists(dir + "/" + id + ".stl")) {
          const MeshExtent e = mesh_extent(dir + "/" + id + ".stl");
          CHECK(e.rho_min == Approx(t->r_inner).epsilon(rel));
          CHECK(e.rho_max == Approx(t->r_outer).epsilon(rel));
          CHECK(e.z_max == Approx(t->z_top).epsilon(rel));
        } else {
          REQUIRE(t->r_inner == t->r_outer);  // only a volume-less tube is a primitive
          CHECK(primitive_radius(deck, id) == Approx(t->r_outer).epsilon(rel));
        }
      }
      if (const Plate* p = std::get_if<Plate>(&w)) {
        const std::string id = "plate" + std::to_string(++plate);
        INFO(id);
        const MeshExtent e = mesh_extent(dir + "/" + id + ".stl", p->angle);
        CHECK(e.u_min == Approx(std::max(p->r_inner, kPlateAxisGap)).epsilon(rel));
        CHECK(e.u_max == Approx(p->r_outer).epsilon(rel));
        CHECK(e.v_max == Approx(p->half_thickness).margin(1e-9));
        CHECK(e.z_max == Approx(p->z_top).epsilon(rel));
      }
    }
    CHECK(tube == scene.inserts.count);
    CHECK(plate == scene.plates.count);
    CHECK(fix_line(deck, "tube" + std::to_string(tube + 1)).empty());
  }
}
