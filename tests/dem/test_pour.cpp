// dem_pack end to end on small scenes: containment, overlaps, determinism, narrow gaps, reporting.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>

#include "core/input_error.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "geometry/wall.hpp"
#include "geometry/wall_set.hpp"
#include "packers/dem/dem_packer.hpp"
#include "tests/dem/dem_test_support.hpp"
#include "tests/refused_key.hpp"

using namespace packbed;
using packbed::dem::test::small_pour_scene;

namespace {

void check_contained(const Scene& scene, const DemResult& r) {
  const WallSet walls = build_walls(scene);
  const double d = 2 * r.packing.radii.minCoeff();
  for (std::size_t i = 0; i < r.packing.size(); ++i) {
    const Vec3 x = r.packing.centres.col(i);
    const double rad = r.packing.radii[i];
    INFO("sphere " << i << " at " << x.transpose());
    REQUIRE(std::hypot(x.x(), x.y()) < walls.radius - rad + 0.01 * d);
    REQUIRE(x.z() > rad - 0.01 * d);
    REQUIRE(admits(walls, x, rad, 0.01 * d));  // no wall overlapped by more than 1 % of d
  }
}

}  // namespace

TEST_CASE("Rain pour into a scene with a tube and a plate stays inside, with small overlaps", "[regression]") {
  const Scene scene = small_pour_scene(DemParameters::Pouring::rain, 150);
  const std::vector<double> radii(150, 1e-3);
  const DemResult r = dem_pack(scene, radii, 1);
  for (const auto& w : r.stats.warnings) WARN(w);
  CHECK(r.stats.inserted == 150);
  CHECK(r.stats.requested == 150);
  CHECK(r.packing.size() == 150);
  check_contained(scene, r);
  CHECK(r.stats.final_max_overlap_rel < 0.01);
  CHECK(r.stats.max_overlap_rel < 0.05);
  CHECK(r.stats.settled);
  CHECK(r.stats.dt_s == Approx(0.15 * r.stats.rayleigh_time_s));
  CHECK(r.stats.steps > 0);
  CHECK(r.stats.physical_time_s == Approx(r.stats.steps * r.stats.dt_s));
  // The bed lies below the tube top with most spheres settled near the floor.
  CHECK(r.packing.centres.row(2).maxCoeff() < 0.015);
}

TEST_CASE("Same seed gives identical packings for one and two threads (dem_pack)", "[regression]") {
  // 700 spheres: above the stepper's 600 per thread, so a second thread really runs (with fewer the
  // team shrinks to one and the comparison would prove nothing). A cloud thrown down at 0.5 m/s onto
  // the floor, the tube and the plate: 8 ms of impacts and contacts across both threads' blocks.
  Scene scene = small_pour_scene(DemParameters::Pouring::cloud, 700, [](Scene& s) {
    s.container.diameter = 0.040;
    s.dem.initial_velocity = 0.5;
    s.dem.max_time = 0.008;
  });
  const std::vector<double> radii(700, 1e-3);
  const DemResult a = dem_pack(scene, radii, 2);
  REQUIRE(a.packing.size() == 700);
  CHECK(a.stats.max_overlap_rel > 0.0);  // spheres did touch
  const DemResult c = dem_pack(scene, radii, 1);
  CHECK(c.stats.threads_used == 1);
  if (omp_get_num_procs() >= 2) {
    CHECK(a.stats.threads_used == 2);
  } else {
    WARN("one processor: the stepper ran both pours on one thread, so this compares one thread with itself");
    CHECK(a.stats.threads_used == 1);
  }
  // Forces are summed in list order for any team (packers/dem/stepper.hpp): one thread gives the
  // same bed as two, bit for bit.
  CHECK((a.packing.centres - c.packing.centres).cwiseAbs().maxCoeff() == 0.0);
  scene.seed = 43;
  const DemResult e = dem_pack(scene, radii, 1);
  CHECK((e.packing.centres - c.packing.centres).cwiseAbs().maxCoeff() > 1e-4);
}

TEST_CASE("Narrow gaps between tubes (D'/d = 2.3) fill without spheres crossing walls", "[regression]") {
  // Two volume-less tubes, D' = D/5 = 2.3 d with d = 2 mm.
  const double d = 2e-3, dprime = 2.3 * d;
  const Scene scene = small_pour_scene(DemParameters::Pouring::rain, 160, [&](Scene& s) {
    s.container.diameter = 5 * dprime;
    s.inserts.count = 2;
    s.inserts.radii = {0.5 * dprime, 1.5 * dprime};
    s.inserts.height = 0.03;
    s.plates = RadialPlates{};
    s.dem.insertion_rate = 6000;
  });
  const std::vector<double> radii(160, d / 2);
  const DemResult r = dem_pack(scene, radii, 1);
  for (const auto& w : r.stats.warnings) WARN(w);
  CHECK(r.stats.inserted == 160);
  check_contained(scene, r);
  CHECK(r.stats.final_max_overlap_rel < 0.01);
  // Every sphere lies entirely inside one annulus (or the core).
  for (std::size_t i = 0; i < r.packing.size(); ++i) {
    const double rho = std::hypot(r.packing.centres(0, i), r.packing.centres(1, i));
    for (double a : scene.inserts.radii) REQUIRE(std::abs(rho - a) > d / 2 - 0.01 * d);
  }
}

TEST_CASE("Cloud insertion that cannot place the whole pool says so", "[unit]") {
  Scene scene = small_pour_scene(DemParameters::Pouring::cloud, 400);
  scene.dem.insertion_z_min = 0.02;
  scene.dem.insertion_z_max = 0.025;  // room for a few dozen spheres only
  scene.dem.max_time = 0.008;
  const std::vector<double> radii(400, 1e-3);
  const DemResult r = dem_pack(scene, radii, 1);
  CHECK(r.stats.inserted < r.stats.requested);
  CHECK(r.stats.inserted > 0);
  bool said = false;
  for (const auto& w : r.stats.warnings) said = said || w.find("placed") != std::string::npos;
  CHECK(said);
  CHECK_FALSE(r.stats.settled);
}

TEST_CASE("A resolved cloud scene gets a slab that holds the whole pool", "[unit]") {
  // 1,500 spheres of 2 mm in a 25 mm tube: a rain slab (ten diameters) could hold them only at a
  // packing fraction of 0.64, so the cloud must be sized for the pool, not given the rain's slab.
  Scene raw;
  raw.container.diameter = 0.025;
  raw.container.height = 0.1;
  raw.sizes.classes = {{2e-3, 1.0}};
  raw.amount.count = 1500;
  raw.dem.pouring = DemParameters::Pouring::cloud;
  raw.dem.max_time = 2e-3;  // insertion only
  const Scene scene = resolve(raw);
  const DemResult r = dem_pack(scene, std::vector<double>(1500, 1e-3), 1);
  CHECK(r.stats.inserted == 1500);
  for (const auto& w : r.stats.warnings) CHECK(w.find("placed") == std::string::npos);
  CHECK(r.stats.insertion_z_max - r.stats.insertion_z_min > 0.05);  // dilute: several times the bed
  check_contained(scene, r);
}

TEST_CASE("dem_pack rejects bad parameters with the key named", "[unit]") {
  Scene scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  const std::vector<double> radii(10, 1e-3);
  scene.dem.insertion_rate = 0;
  CHECK_THROWS_AS(dem_pack(scene, radii, 1), InputError);
  scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  CHECK_THROWS_AS(dem_pack(scene, radii, 0), InputError);
  CHECK_THROWS_AS(dem_pack(scene, {}, 1), InputError);
  scene.dem.dt = 0.5 * 0.5 * 2.7e-5;  // fine
  scene.dem.max_time = 1e-4;
  const DemResult r = dem_pack(scene, radii, 1);
  CHECK(r.stats.dt_s == scene.dem.dt);
  scene.dem.dt = -1;
  CHECK_THROWS_AS(dem_pack(scene, radii, 1), InputError);  // resolve's check, run again by the packer
}

TEST_CASE("a DEM step above 0.2 Rayleigh times is warned about once, by resolve", "[unit]") {
  const Scene scene = small_pour_scene(DemParameters::Pouring::rain, 10, [](Scene& s) {
    s.dem.dt = 1e-5;  // above 0.2 t_R for 2 mm glass
    s.dem.max_time = 1e-4;
  });
  auto mentions_rayleigh = [](const std::string& w) { return w.find("Rayleigh") != std::string::npos; };
  int warned = 0;
  for (const Note& w : scene.warnings) warned += mentions_rayleigh(w.text);
  CHECK(warned == 1);
  const DemResult r = dem_pack(scene, std::vector<double>(10, 1e-3), 1);
  for (const std::string& w : r.stats.warnings) CHECK_FALSE(mentions_rayleigh(w));
}

TEST_CASE("dem_pack takes its rain slab and skin from the resolved scene only", "[unit]") {
  const std::vector<double> radii(10, 1e-3);
  auto key_of = [&](const Scene& scene) { return packbed::test::refused_key([&] { dem_pack(scene, radii, 1); }); };
  Scene scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  scene.dem.insertion_z_min = scene.dem.insertion_z_max = 0;  // as if never resolved: no rule of its own
  CHECK(key_of(scene) == "dem.insertion_z_max");
  scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  std::swap(scene.dem.insertion_z_min, scene.dem.insertion_z_max);  // edited after resolve: upside down
  CHECK(key_of(scene) == "dem.insertion_z_max");
  scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  scene.dem.skin = 0;
  CHECK(key_of(scene) == "dem.skin");
  scene = small_pour_scene(DemParameters::Pouring::rain, 10);
  CHECK(scene.dem.skin == 0.25 * 2e-3);  // resolve's rule
}

TEST_CASE("The motion settle rule stops a pour whose spheres have stopped moving, not one still moving",
          "[regression]") {
  // The same pour with and without dem.settle_displacement_fraction: identical until the rule fires,
  // so the beds differ only by what moved after it, which must be a small fraction of a diameter.
  // A strict energy threshold keeps the plain pour going while the last vibrations die away.
  Scene scene = small_pour_scene(DemParameters::Pouring::rain, 150);
  scene.dem.settle_kinetic_energy = 1e-12;
  scene.dem.settle_max_velocity = 1e-3;
  scene.dem.max_time = 2.0;
  const std::vector<double> radii(150, 1e-3);
  const DemResult plain = dem_pack(scene, radii, 1);
  REQUIRE(plain.stats.settled);
  CHECK(plain.stats.settled_by == "kinetic energy");
  scene.dem.settle_displacement_fraction = 1e-2;
  const DemResult early = dem_pack(scene, radii, 1);
  REQUIRE(early.stats.settled);
  CHECK(early.stats.settled_by == "motion");
  CHECK(early.stats.steps < plain.stats.steps);
  CHECK(early.stats.shortcuts == std::vector<std::string>{"settle_displacement_fraction = 0.01"});
  const double d = 2e-3;
  const double moved = (early.packing.centres - plain.packing.centres).colwise().norm().maxCoeff();
  INFO("largest displacement after the rule fired: " << moved / d << " d; steps " << early.stats.steps << " of "
                                                    << plain.stats.steps);
  CHECK(moved < 0.05 * d);  // 0.02 d here: the bed still creeps a little after the rule fires
  // While the rain still falls the rule cannot fire: the last sphere lands after insertion ends.
  CHECK(early.stats.physical_time_s > 150 / scene.dem.insertion_rate);
}
