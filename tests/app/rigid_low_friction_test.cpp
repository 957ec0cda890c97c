// The pour that used to hang: b_screen with 3 inserts at friction 0.01, seed 10. Up to the sixth
// rigid version its deep awake cells crept at the sleep speed and it never settled in 3 s (exit 4);
// with overlaps pushed out through the velocities it settles in under a second of pour. A half bed
// (20,000 spheres, about 15 s on two threads), so [slow], which ctest skips: run it with
// `build/tests/app/tests_app "rigid: the friction-0.01 pour*"`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

TEST_CASE("rigid: the friction-0.01 pour that crept for 3 s (b_screen, 3 inserts, seed 10) settles", "[slow]") {
  const fs::path dir = scratch_dir() / "low_friction_seed10";
  fs::remove_all(dir);
  const std::string scene = std::string(PACKBED_SOURCE_DIR) + "/data/scenes/b_screen.toml";
  const auto run = run_packbed("--method rigid --scene '" + scene +
                               "' --inserts 3 --friction 0.01 --seed 10 --threads 2 --out '" + dir.string() + "'");
  INFO(run.err);
  REQUIRE(run.code == 0);
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  CHECK(report["rigid"]["settled"].get<bool>());
  CHECK(report["rigid"]["physical_time_s"].get<double>() < 1.5);
  CHECK(report["rigid"]["final_max_overlap_rel"].get<double>() <= 1e-9);
}
