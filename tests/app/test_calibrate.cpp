// Calibration: the bracketed root search on synthetic monotone responses (smooth, noisy, decreasing),
// the out-of-reach error after exactly the two bracket ends, and `packbed calibrate` end to end.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/calibration.hpp"
#include "core/input_error.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using namespace packbed;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;

namespace {

// Porosity-like response rising with friction and levelling off, as DEM pours do.
double smooth(double mu) { return 0.36 + 0.08 * std::tanh(4 * mu); }

CalibrationSearch search(double target, double lo, double hi, double tolerance, int max_evaluations) {
  CalibrationSearch s;
  s.target = target;
  s.lo = lo;
  s.hi = hi;
  s.tolerance = tolerance;
  s.max_evaluations = max_evaluations;
  return s;
}

}  // namespace

TEST_CASE("calibration converges on a smooth monotone response", "[unit]") {
  int calls = 0;
  std::vector<CalibrationStep> seen;
  const auto f = [&](double x) { ++calls; return smooth(x); };
  const CalibrationResult r = calibrate(f, search(0.40, 0.0, 1.0, 1e-5, 10), [&](const CalibrationStep& s) { seen.push_back(s); });
  REQUIRE(r.converged);
  CHECK(std::abs(r.response - 0.40) <= 1e-5);
  CHECK(std::abs(smooth(r.value) - 0.40) <= 1e-5);
  CHECK(r.value == Approx(std::atanh(0.5) / 4).epsilon(1e-3));  // the exact root
  CHECK(calls == static_cast<int>(r.steps.size()));
  CHECK(seen.size() == r.steps.size());
  CHECK(r.steps[0].value == 0.0);  // the bracket ends first
  CHECK(r.steps[1].value == 1.0);
  // Bisection would need about log2(1 / 1e-4) = 13 halvings for this tolerance; regula falsi far fewer.
  CHECK(r.steps.size() <= 10);
}

TEST_CASE("calibration handles decreasing and noisy responses inside the bracket", "[unit]") {
  const CalibrationResult down = calibrate([](double x) { return 0.5 - 0.1 * x * x; }, search(0.45, 0.0, 1.0, 1e-4, 12));
  REQUIRE(down.converged);
  CHECK(down.value == Approx(std::sqrt(0.5)).epsilon(2e-3));
  // Seed-to-seed spread of a few 1e-4 on top of the trend; the tolerance is larger than the noise.
  int k = 0;
  const auto noisy = [&](double x) { return smooth(x) + 4e-4 * std::sin(12345.0 * ++k); };
  const CalibrationResult n = calibrate(noisy, search(0.41, 0.0, 1.0, 1e-3, 12));
  REQUIRE(n.converged);
  CHECK(std::abs(n.response - 0.41) <= 1e-3);
  CHECK(std::abs(smooth(n.value) - 0.41) <= 1.5e-3);
  for (const CalibrationStep& s : n.steps) {
    CHECK(s.value >= 0.0);
    CHECK(s.value <= 1.0);
  }
}

TEST_CASE("calibration stops with a clear error when the target is out of reach", "[unit]") {
  int calls = 0;
  const auto f = [&](double x) { ++calls; return smooth(x); };
  try {
    calibrate(f, search(0.47, 0.05, 0.6, 0.002, 8));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.key() == "--target-porosity");
    const std::string what = e.what();
    CHECK(what.find("0.47") != std::string::npos);
    CHECK(what.find("0.3758") != std::string::npos);  // smooth(0.05) = 0.37579, the reachable minimum
    CHECK(what.find("0.4387") != std::string::npos);  // smooth(0.6) = 0.43869, the maximum
  }
  CHECK(calls == 2);  // only the bracket ends
  calls = 0;
  CHECK_THROWS_AS(calibrate(f, search(0.30, 0.05, 0.6, 0.002, 8)), InputError);
  CHECK(calls == 2);
}

TEST_CASE("calibration accepts a bracket end and reports the closest run when out of runs", "[unit]") {
  const CalibrationResult at_end = calibrate(smooth, search(smooth(1.0) + 1e-4, 0.0, 1.0, 1e-3, 8));
  CHECK(at_end.converged);
  CHECK(at_end.steps.size() == 2);
  CHECK(at_end.value == 1.0);
  const CalibrationResult short_of_runs = calibrate(smooth, search(0.40, 0.0, 1.0, 1e-12, 4));
  CHECK_FALSE(short_of_runs.converged);
  CHECK(short_of_runs.steps.size() == 4);
  double best = 1;
  for (const CalibrationStep& s : short_of_runs.steps) best = std::min(best, std::abs(s.response - 0.40));
  CHECK(std::abs(short_of_runs.response - 0.40) == best);
  CHECK_THROWS_AS(calibrate(smooth, search(0.4, 1.0, 0.0, 1e-3, 8)), std::invalid_argument);
}

TEST_CASE("packbed calibrate: bad options are input errors before any DEM run", "[regression]") {
  const std::string base = "calibrate --scene '" + packbed::testing::small_b_scene + "' ";
  const auto p = run_packbed(base + "--target-porosity 0.4 --param restitution");
  CHECK(p.code == 2);
  CHECK(p.err.find("--param") != std::string::npos);
  const auto b = run_packbed(base + "--target-porosity 0.4 --param friction --bracket 0.5");
  CHECK(b.code == 2);
  CHECK(b.err.find("--bracket") != std::string::npos);
  const auto t = run_packbed(base + "--target-porosity 1.4 --param friction");
  CHECK(t.code == 2);
  CHECK(t.err.find("--target-porosity") != std::string::npos);
  const auto m = run_packbed(base + "--target-porosity 0.4 --param friction --max-runs 1");
  CHECK(m.code == 2);
  CHECK(m.err.find("--max-runs") != std::string::npos);
  const auto f = run_packbed(base + "--target-porosity 0.4 --param friction --friction 0.3");
  CHECK(f.code == 2);
  CHECK(f.err.find("--friction") != std::string::npos);
  for (const auto* r : {&p, &b, &t, &m, &f}) CHECK(r->out.find("run") == std::string::npos);  // nothing packed
}

TEST_CASE("packbed calibrate: an unreachable target stops after the two bracket ends", "[slow]") {
  const fs::path scene = scratch_dir() / "calibrate_tiny.toml";
  std::ofstream(scene) << "name = \"tiny\"\nseed = 5\n[container]\ndiameter = 0.025\nheight = 0.06\n"
                          "[inserts]\ncount = 1\n[particles]\nbasis = \"number\"\n"
                          "sizes = [ { diameter = 0.003, fraction = 1.0 } ]\ncount = 700\n"
                          "[analysis]\nwindow_height = 0.004\nwindow_count = 2\nmc_points = 20000\n";
  const auto r = run_packbed("calibrate --scene '" + scene.string() +
                             "' --target-porosity 0.9 --param friction --bracket 0.1,0.3 --threads 1");
  CHECK(r.code == 2);
  CHECK(r.err.find("--target-porosity") != std::string::npos);
  CHECK(r.err.find("out of reach") != std::string::npos);
  int runs = 0;
  for (std::size_t at = r.out.find("\n   "); at != std::string::npos; at = r.out.find("\n   ", at + 1)) ++runs;
  CHECK(runs == 2);  // rows "   1 ..." and "   2 ..."
}

TEST_CASE("packbed calibrate --method rigid: the rows are rigid pours at those frictions; drop is refused",
          "[regression]") {
  const std::string scene = packbed::testing::tiny_scene_file("calibrate_rigid", "[inserts]\ncount = 1\n");
  const auto r = run_packbed("calibrate --scene '" + scene +
                             "' --method rigid --target-porosity 0.9 --param friction --bracket 0.02,0.5 --threads 1");
  INFO(r.out << r.err);
  CHECK(r.code == 2);  // out of reach: stops after the two bracket ends
  CHECK(r.out.find("by rigid") != std::string::npos);
  // Row k: "   k   friction   porosity ...". Each must be what a plain rigid pour at that friction gives.
  std::vector<double> row_porosity;
  for (const std::string& line : packbed::testing::text_lines(r.out)) {
    int k = 0;
    double friction = 0, porosity = 0;
    if (std::sscanf(line.c_str(), "%d %lf %lf", &k, &friction, &porosity) != 3) continue;
    const fs::path dir = scratch_dir() / ("calibrate_rigid_" + std::to_string(k));
    fs::remove_all(dir);
    const auto plain = run_packbed("--method rigid --scene '" + scene + "' --friction " + std::to_string(friction) +
                                   " --threads 1 --out '" + dir.string() + "'");
    REQUIRE(plain.code == 0);
    const double plain_porosity =
        nlohmann::json::parse(packbed::testing::slurp(dir / "report.json"))["porosity"]["bulk"]["mean"].get<double>();
    CHECK(porosity == Approx(plain_porosity).margin(1e-5));  // printed to 5 decimals
    row_porosity.push_back(porosity);
  }
  REQUIRE(row_porosity.size() == 2);
  CHECK(row_porosity[1] > row_porosity[0]);  // friction loosens a rigid bed, as it does a DEM bed

  const auto drop = run_packbed("calibrate --scene '" + scene + "' --method drop --target-porosity 0.4 --param friction");
  CHECK(drop.code == 2);
  CHECK(drop.err.find("--method") != std::string::npos);
  CHECK(drop.err.find("does not model friction") != std::string::npos);
}

TEST_CASE("packbed calibrate: a pour that does not finish is said, per run, not used silently", "[regression]") {
  // 700 spheres settle at about 0.73 s of pour: cut at 0.6 s, every pour is inserted but unsettled.
  const std::string scene =
      packbed::testing::tiny_scene_file("calibrate_unsettled", "[inserts]\ncount = 1\n[rigid]\nmax_time = 0.6\n");
  const auto r = run_packbed("calibrate --scene '" + scene +
                             "' --method rigid --target-porosity 0.9 --param friction --bracket 0.02,0.5 --threads 1");
  INFO(r.out << r.err);
  CHECK(r.code == 2);  // out of reach after the two bracket ends, as above
  int warned = 0;
  for (const std::string& line : packbed::testing::text_lines(r.err))
    warned += line.find("warning: rigid run at friction") != std::string::npos &&
              line.find("pour incomplete") != std::string::npos && line.find("did not settle") != std::string::npos;
  CHECK(warned == 2);
  // A search that ends (a tolerance every pour meets) writes calibrate.json: each row says its pour
  // did not finish, and so does the summary.
  const fs::path out = scratch_dir() / "calibrate_unsettled_out";
  fs::remove_all(out);
  const auto c = run_packbed("calibrate --scene '" + scene +
                             "' --method rigid --target-porosity 0.5 --tolerance 0.4 --param friction --bracket 0.02,0.5"
                             " --threads 1 --out '" + out.string() + "'");
  INFO(c.out << c.err);
  REQUIRE(c.code == 0);
  const auto report = nlohmann::json::parse(packbed::testing::slurp(out / "calibrate.json"));
  REQUIRE(!report["runs"].empty());
  for (const auto& row : report["runs"]) CHECK(row.value("pour_incomplete", "").find("did not settle") != std::string::npos);
  CHECK(c.out.find(std::to_string(report["runs"].size()) + " of the " + std::to_string(report["runs"].size()) +
                   " pours did not finish") != std::string::npos);
  // The same scene without the cut finishes: no warning. (Not from friction 0.02: that end of the
  // bracket leaves the column inside the insert, 2.8 sphere diameters wide, awake and sliding past
  // max_time on some seeds; README "rigid: dem's numbers in a tenth of its time".)
  const std::string full = packbed::testing::tiny_scene_file("calibrate_settled", "[inserts]\ncount = 1\n");
  const auto f = run_packbed("calibrate --scene '" + full +
                             "' --method rigid --target-porosity 0.9 --param friction --bracket 0.05,0.5 --threads 1");
  CHECK(f.err.find("pour incomplete") == std::string::npos);
}
