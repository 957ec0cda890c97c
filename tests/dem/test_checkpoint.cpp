// Checkpoints of DEM runs: a stepper or a whole pour saved mid-run and read back continues bit for
// bit, on one and two threads; a checkpoint of another pool is refused.
#include <catch2/catch.hpp>

#include <omp.h>

#include <filesystem>
#include <sstream>

#include "core/stop_request.hpp"
#include "packers/dem/dem_packer.hpp"
#include "tests/dem/dem_test_support.hpp"
#include "tests/scratch_dir.hpp"

using namespace packbed;
using namespace packbed::dem;
using namespace packbed::dem::test;

namespace {

// 60 spheres in five layers of 4 x 3 (neighbours in a layer touch) falling onto the floor and onto
// each other, spatially sorted: contacts, springs and reordering are all in play.
Stepper<HertzHistory> column(int capacity) {
  StepperSettings set = settings(2e-6, Vec3(0, 0, -9.81), 2e-4);
  set.sort_spatially = true;
  Stepper<HertzHistory> s(floor_only(), params(0.4, 0.5), params(0.4, 0.5), set, capacity);
  for (int i = 0; i < 60; ++i)
    s.add(Vec3(0.001999 * (i % 4) + 1e-4 * (i / 12), 0.001999 * ((i / 4) % 3), 0.0011 + 0.0023 * (i / 12)), Vec3::Zero(), 1e-3, 2500);
  return s;
}

// The small scene of the pour tests; the cloud is thrown down at 0.5 m/s into a 40 mm cylinder for
// 8 ms (as the thread test does), the rain settles.
Scene pour_scene(DemParameters::Pouring pouring, int count) {
  return small_pour_scene(pouring, count, [pouring](Scene& s) {
    if (pouring != DemParameters::Pouring::cloud) return;
    s.container.diameter = 0.040;
    s.dem.initial_velocity = 0.5;
    s.dem.max_time = 0.008;
  });
}

// A progress callback that asks for a stop at its n-th call (every 1000 steps).
Progress stop_at_call(int n) {
  auto calls = std::make_shared<int>(0);
  return [calls, n](std::int64_t, std::int64_t) {
    if (++*calls == n) request_stop();
  };
}

}  // namespace

TEST_CASE("A stepper read back from its state continues bit for bit", "[unit]") {
  Stepper<HertzHistory> a = column(60);
  a.run(15000);  // 30 ms: the layers have met
  REQUIRE(a.touching_pairs() > 0);  // springs hold history at the checkpoint
  std::stringstream state;
  StateWriter out(state);
  a.write_state(out);
  REQUIRE(out.ok());
  a.run(3000);

  Stepper<HertzHistory> b = column(60);  // same construction; its state is replaced
  StateReader in(state);
  b.read_state(in);
  b.run(3000);
  CHECK(b.steps() == a.steps());
  CHECK(b.rebuilds() == a.rebuilds());
  CHECK(b.ids() == a.ids());
  CHECK((b.particles().position.leftCols(60) - a.particles().position.leftCols(60)).cwiseAbs().maxCoeff() == 0.0);
  CHECK((b.particles().angular_velocity.leftCols(60) - a.particles().angular_velocity.leftCols(60)).cwiseAbs().maxCoeff() == 0.0);

  // A stepper of another capacity is another pool.
  Stepper<HertzHistory> c = column(61);
  std::stringstream again;
  StateWriter out2(again);
  a.write_state(out2);
  StateReader in2(again);
  CHECK_THROWS_AS(c.read_state(in2), StateFileError);
}

TEST_CASE("A rain pour stopped mid-insertion and resumed ends with the same packing", "[regression]") {
  const Scene scene = pour_scene(DemParameters::Pouring::rain, 150);
  const std::vector<double> radii(150, 1e-3);
  const DemResult plain = dem_pack(scene, radii, 1);
  REQUIRE(plain.stats.settled);

  const auto dir = packbed::testing::scratch_dir("packbed_checkpoint");
  DemCheckpoints checkpoints{(dir / "rain.state").string(), 0.0, false};
  // Stopped after 20,000 steps: the rain (4,000 spheres/s) is still falling.
  CHECK_THROWS_AS(dem_pack(scene, radii, 1, stop_at_call(20), checkpoints), DemInterrupted);
  REQUIRE(std::filesystem::exists(checkpoints.path));
  checkpoints.resume = true;
  const DemResult resumed = dem_pack(scene, radii, 1, {}, checkpoints);
  CHECK(resumed.stats.resumes == 1);
  CHECK(resumed.stats.steps == plain.stats.steps);
  CHECK(resumed.stats.settled);
  CHECK(resumed.stats.warnings == plain.stats.warnings);
  REQUIRE(resumed.packing.size() == plain.packing.size());
  CHECK((resumed.packing.centres - plain.packing.centres).cwiseAbs().maxCoeff() == 0.0);

  // The checkpoint belongs to seed 42's pool: another seed is refused.
  Scene other = scene;
  other.seed = 43;
  CHECK_THROWS_AS(dem_pack(other, radii, 1, {}, checkpoints), StateFileError);
}

TEST_CASE("A pour checkpointed on two threads resumes on one or two threads to the same bits", "[regression]") {
  // 700 spheres: above the stepper's 600 per thread, so the second thread really runs.
  const Scene scene = pour_scene(DemParameters::Pouring::cloud, 700);
  const std::vector<double> radii(700, 1e-3);
  const DemResult plain = dem_pack(scene, radii, 2);
  if (omp_get_num_procs() >= 2) {
    CHECK(plain.stats.threads_used == 2);
  } else {
    WARN("one processor: both segments ran on one thread");
  }
  const auto dir = packbed::testing::scratch_dir("packbed_checkpoint");
  DemCheckpoints checkpoints{(dir / "cloud.state").string(), 0.0, false};
  CHECK_THROWS_AS(dem_pack(scene, radii, 2, stop_at_call(1), checkpoints), DemInterrupted);  // of about 2,000 steps
  checkpoints.resume = true;
  for (int threads : {2, 1}) {
    INFO(threads << " threads after the resume");
    const DemResult resumed = dem_pack(scene, radii, threads, {}, checkpoints);
    CHECK(resumed.stats.steps == plain.stats.steps);
    CHECK((resumed.packing.centres - plain.packing.centres).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("A pour with sleeping stopped while spheres sleep resumes to the same bits", "[regression]") {
  const Scene scene = small_pour_scene(DemParameters::Pouring::rain, 150, [](Scene& s) { s.dem.sleeping = true; });
  const std::vector<double> radii(150, 1e-3);
  const DemResult plain = dem_pack(scene, radii, 1);
  REQUIRE(plain.stats.settled);
  REQUIRE(plain.stats.sleeps > 0);

  const auto dir = packbed::testing::scratch_dir("packbed_checkpoint");
  DemCheckpoints checkpoints{(dir / "sleeping.state").string(), 0.0, false};
  // 20,000 steps: 0.08 s, the first spheres have slept.
  CHECK_THROWS_AS(dem_pack(scene, radii, 1, stop_at_call(20), checkpoints), DemInterrupted);
  checkpoints.resume = true;
  const DemResult resumed = dem_pack(scene, radii, 1, {}, checkpoints);
  CHECK(resumed.stats.steps == plain.stats.steps);
  CHECK(resumed.stats.sleeps == plain.stats.sleeps);
  CHECK(resumed.stats.wakes == plain.stats.wakes);
  CHECK(resumed.stats.mean_awake_fraction == plain.stats.mean_awake_fraction);
  CHECK((resumed.packing.centres - plain.packing.centres).cwiseAbs().maxCoeff() == 0.0);
}
