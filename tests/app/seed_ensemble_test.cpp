// `--repeat K`: the ensemble statistics are those of the per-seed pours (each also written), the
// seeds are consecutive, spreading the pours over threads changes nothing, and a bad K is refused.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "porosity/seed_ensemble.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_scene = packbed::testing::small_b_scene;

nlohmann::json repeat_into(const std::string& name, const std::string& extra) {
  const fs::path dir = scratch_dir() / name;
  fs::remove_all(dir);
  const auto r = run_packbed("--method drop --scene '" + small_scene + "' --seed 11 " + extra + " --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("over 3 seeds") != std::string::npos);
  return nlohmann::json::parse(slurp(dir / "report.json"));
}

}  // namespace

TEST_CASE("seed_ensemble: mean, sample std and standard error over the seeds, per cell too", "[unit]") {
  std::vector<packbed::AnalysisReport> reports(4);
  const double bulk[] = {0.40, 0.41, 0.43, 0.42};
  for (int k = 0; k < 4; ++k) {
    reports[k].bulk_mean = bulk[k];
    reports[k].cells.resize(2);
    reports[k].cells[0].cell.name = "centre";
    reports[k].cells[1].cell.name = "annulus 1";
    reports[k].cells[0].porosity = 0.5;
    reports[k].cells[1].porosity = bulk[k] + 0.01;
  }
  const std::vector<const packbed::AnalysisReport*> ptrs = {&reports[0], &reports[1], &reports[2], &reports[3]};
  const packbed::SeedEnsemble e = packbed::seed_ensemble({7, 8, 9, 10}, ptrs);
  const double sd = std::sqrt((0.015 * 0.015 + 0.005 * 0.005) * 2 / 3);  // deviations ±0.015, ±0.005
  CHECK(e.bulk_stats.n == 4);
  CHECK(e.bulk_stats.mean == Approx(0.415).epsilon(1e-12));
  CHECK(e.bulk_stats.std == Approx(sd).epsilon(1e-12));
  CHECK(e.bulk_stats.standard_error == Approx(sd / 2).epsilon(1e-12));
  REQUIRE(e.cells.size() == 2);
  CHECK(e.cells[0].porosity.std == 0.0);
  CHECK(e.cells[1].name == "annulus 1");
  CHECK(e.cells[1].porosity.mean == Approx(0.425).epsilon(1e-12));
  reports[2].cells[1].cell.name = "other";
  CHECK_THROWS(packbed::seed_ensemble({7, 8, 9, 10}, ptrs));
}

TEST_CASE("packbed --repeat 3 pours seeds s..s+2, reports their ensemble and writes every pour", "[regression]") {
  const nlohmann::json report = repeat_into("repeat3", "--repeat 3 --threads 1");
  const nlohmann::json& e = report["porosity"]["ensemble"];
  REQUIRE(e["k"] == 3);
  CHECK(e["seeds"] == nlohmann::json::array({11, 12, 13}));
  CHECK(e["excluded_seeds"].empty());
  const std::vector<double> values = e["values"];
  REQUIRE(values.size() == 3);
  // The first seed's pour is the top-level report, the others are written under seed_S/.
  CHECK(values[0] == report["porosity"]["bulk"]["mean"].get<double>());
  const fs::path dir = scratch_dir() / "repeat3";
  for (int k = 1; k < 3; ++k) {
    const fs::path seed_dir = dir / ("seed_" + std::to_string(11 + k));
    REQUIRE(fs::exists(seed_dir / "particles.csv"));
    const nlohmann::json r = nlohmann::json::parse(slurp(seed_dir / "report.json"));
    CHECK(r["seed"] == 11 + k);
    CHECK(values[k] == r["porosity"]["bulk"]["mean"].get<double>());
  }
  CHECK((values[0] != values[1] || values[1] != values[2]));  // the seeds give different pours
  const double mean = (values[0] + values[1] + values[2]) / 3;
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  CHECK(e["mean"].get<double>() == Approx(mean).epsilon(1e-12));
  CHECK(e["std"].get<double>() == Approx(std::sqrt(ss / 2)).epsilon(1e-12));
  CHECK(e["stderr"].get<double>() == Approx(std::sqrt(ss / 2) / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(e["cells"].size() == report["porosity"]["cells"].size());
}

TEST_CASE("packbed --repeat gives the same ensemble with the pours side by side or one after another", "[regression]") {
  const nlohmann::json one = repeat_into("repeat_t1", "--repeat 3 --threads 1");
  const nlohmann::json two = repeat_into("repeat_t2", "--repeat 3 --threads 2");
  CHECK(one["porosity"]["ensemble"]["values"] == two["porosity"]["ensemble"]["values"]);
  CHECK(one["porosity"]["ensemble"]["cells"] == two["porosity"]["ensemble"]["cells"]);
}

TEST_CASE("packbed --repeat 0 is refused before packing, naming the option, with nothing written", "[regression]") {
  const fs::path dir = scratch_dir() / "repeat0";
  fs::remove_all(dir);
  const auto r = run_packbed("--method drop --scene '" + small_scene + "' --repeat 0 --out '" + dir.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("--repeat") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}
