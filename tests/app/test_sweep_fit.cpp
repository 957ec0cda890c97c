// `packbed sweep --fit` on a small grid end to end, and `packbed estimate --fit` reading its sweep.json:
// the curve at a design's D'/d, the out-of-range warning, and the errors naming --fit.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

// 40 mm, 2 mm spheres: 1..5 inserts give D'/d = 6.67, 4, 2.86, 2.22, 1.82.
std::string fit_scene() {
  const fs::path p = scratch_dir() / "fit_scene.toml";
  std::ofstream(p) << "name = \"fit\"\nseed = 7\n[container]\ndiameter = 0.04\nheight = 0.1\n"
                      "[particles]\nbasis = \"number\"\nsizes = [ { diameter = 0.002, fraction = 1.0 } ]\n"
                      "count = 4000\n[analysis]\nwindow_height = 0.006\nwindow_count = 2\n";
  return p.string();
}

// The sweep --fit of the grid, packed once for every test case of this file.
const fs::path& fitted_sweep() {
  static const fs::path dir = [] {
    const fs::path d = scratch_dir() / "fit_sweep";
    fs::remove_all(d);
    const auto r = run_packbed("sweep --scene '" + fit_scene() + "' --inserts 0..5 --method drop --fit --out '" +
                               d.string() + "'");
    INFO(r.err);
    REQUIRE(r.code == 0);
    return d;
  }();
  return dir;
}

}  // namespace

TEST_CASE("sweep --fit: the wall correlation over the designs with inserts, in json, md and svg", "[regression]") {
  const fs::path& dir = fitted_sweep();
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "sweep.json"));
  const nlohmann::json& fit = j["fit"];
  REQUIRE(fit["status"] == "ok");
  CHECK(fit["method"] == "drop");
  REQUIRE(fit["points_used"].size() == 5);
  REQUIRE(fit["left_out"].size() == 1);
  CHECK(fit["left_out"][0]["design"] == "i0_p-");
  CHECK(fit["left_out"][0]["reason"].get<std::string>().find("no inserts") == 0);
  for (const auto& d : j["designs"]) CHECK(d["ordered"].is_boolean());  // the order detection ran
  // Porosity falls towards eps_inf as the gap widens: A > 0, B > 0, and the curve explains most of it.
  CHECK(fit["A"].get<double>() > 0);
  CHECK(fit["B"].get<double>() > 0);
  CHECK(fit["r_squared"].get<double>() > 0.8);
  CHECK(fit["r_squared"].get<double>() <= 1.0);
  for (const char* k : {"eps_inf", "A", "B"}) CHECK(fit["standard_errors"][k].get<double>() > 0);
  CHECK(fit["dprime_over_d_range"][0].get<double>() == Approx(20.0 / 11).epsilon(1e-9));
  CHECK(fit["dprime_over_d_range"][1].get<double>() == Approx(20.0 / 3).epsilon(1e-9));
  CHECK(slurp(dir / "sweep.md").find("## Wall correlation fit") != std::string::npos);
  CHECK(slurp(dir / "sweep.svg").find("fit (drop)") != std::string::npos);
}

TEST_CASE("sweep --fit: a grid with too few designs with inserts is refused before packing", "[regression]") {
  const fs::path dir = scratch_dir() / "fit_small";
  fs::remove_all(dir);
  const auto r = run_packbed("sweep --scene '" + fit_scene() + "' --inserts 0..3 --fit --out '" + dir.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("--fit: the grid has 3 designs with inserts") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("estimate --fit: the fitted curve at the design's D'/d, a warning outside the fitted range", "[regression]") {
  const fs::path sweep_json = fitted_sweep() / "sweep.json";
  const nlohmann::json fit = nlohmann::json::parse(slurp(sweep_json))["fit"];
  const std::string base = "estimate --fit '" + sweep_json.string() + "' --scene '" + fit_scene() + "'";
  const auto start = std::chrono::steady_clock::now();
  const auto inside = run_packbed(base + " --inserts 3 --json");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(inside.err);
  REQUIRE(inside.code == 0);
  CHECK(seconds < 2.0);  // nothing is packed
  const nlohmann::json e = nlohmann::json::parse(inside.out);
  const double N = 40.0 / 7 / 2;  // D/(2n+1) over d, volume-less inserts
  CHECK(e["dprime_over_d"].get<double>() == Approx(N).epsilon(1e-12));
  const double expected = fit["eps_inf"].get<double>() + fit["A"].get<double>() * std::exp(-fit["B"].get<double>() * N);
  CHECK(e["porosity"].get<double>() == Approx(expected).epsilon(1e-12));
  CHECK(e["extrapolated"] == false);
  CHECK(inside.err.find("warning") == std::string::npos);

  const auto wide = run_packbed(base + " --inserts 0");  // D'/d = 20, beyond the fitted 1.82 .. 6.67
  CHECK(wide.code == 0);
  CHECK(wide.err.find("packbed: warning: D'/d = 20.000 lies outside the fitted D'/d range") != std::string::npos);
  CHECK(wide.out.find("extrapolated") != std::string::npos);
  CHECK(nlohmann::json::parse(run_packbed(base + " --inserts 0 --json").out)["extrapolated"] == true);

  const fs::path no_fit = scratch_dir() / "no_fit.json";
  std::ofstream(no_fit) << R"({"designs": []})";
  const auto bad = run_packbed("estimate --fit '" + no_fit.string() + "' --scene '" + fit_scene() + "'");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("--fit") != std::string::npos);
  CHECK(bad.err.find("holds no fit") != std::string::npos);
}
