// `packbed export stl` end to end: bad input exits 2 with one error naming the option and writes
// nothing; a bed read with --packing gives the files the manifest lists, the bed porosity the
// analysis gives, and the shrink change the (1 - F)^3 prediction.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_scene = packbed::testing::small_b_scene;

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("export stl: bad input exits 2 naming the option, writes nothing", "[regression]") {
  const fs::path out = scratch_dir() / "stl_bad";
  struct Case {
    std::string args, option;
  };
  for (const Case& c : {Case{"--shrink -0.1", "--shrink"}, Case{"--shrink 1", "--shrink"},
                        Case{"--shrink 1.5", "--shrink"}, Case{"--caps 0.6", "--caps"},
                        Case{"--bridges 0.3 --caps 0.05", "--caps"}, Case{"--bridges 0.9 --shrink 0.2", "--bridges"},
                        Case{"--packing '" + (scratch_dir() / "no_such.csv").string() + "'", "--packing"}}) {
    fs::remove_all(out);
    const auto r = run_packbed("export stl --scene '" + small_scene + "' " + c.args + " --out '" + out.string() + "'");
    INFO(c.args << "\n" << r.err);
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(c.option) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  const auto r = run_packbed("export liggghts --scene '" + small_scene + "' --shrink 0.1 --out '" + out.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("--shrink") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("export stl --packing: manifest, files, bed porosity, shrink change", "[regression]") {
  const fs::path bed = scratch_dir() / "stl_bed", out = scratch_dir() / "stl_out";
  fs::remove_all(bed);
  fs::remove_all(out);
  const auto packed = run_packbed("--method drop --scene '" + small_scene + "' --out '" + bed.string() + "'");
  REQUIRE(packed.code == 0);
  const double bulk = nlohmann::json::parse(slurp(bed / "report.json"))["porosity"]["bulk"]["mean"];
  const double f = 0.02;
  const auto r = run_packbed("export stl --scene '" + small_scene + "' --packing '" + (bed / "particles.csv").string() +
                             "' --shrink " + std::to_string(f) + " --sphere-subdivisions 1 --ascii --out '" +
                             out.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("porosity change") != std::string::npos);
  const auto manifest = nlohmann::json::parse(slurp(out / "stl.json"));
  CHECK(manifest["format"] == "ascii");
  CHECK(manifest["particles"] == 1500);
  CHECK(manifest["porosity"]["bed"].get<double>() == Approx(bulk).epsilon(1e-12));
  const auto& shrink = manifest["treatment"][0];
  CHECK(shrink["name"] == "shrink");
  CHECK(shrink["porosity_change"].get<double>() == Approx((1 - bulk) * (1 - std::pow(1 - f, 3))).epsilon(1e-9));
  for (const auto& s : manifest["solids"]) {
    const std::string text = slurp(out / s["file"].get<std::string>());
    CHECK(text.rfind("solid " + s["name"].get<std::string>() + "\n", 0) == 0);
    CHECK(lines(text) == 2 + 7 * s["triangles"].get<std::size_t>());
  }
  CHECK(fs::exists(out / "walls/outer.stl"));
  CHECK(fs::exists(out / "walls/tube_1.stl"));
  CHECK(fs::exists(out / "walls/floor.stl"));
  CHECK(fs::exists(out / "particles.stl"));
  CHECK(manifest["solids"].back()["triangles"] == 1500 * 80);
}

TEST_CASE("export liggghts with --dem-sleeping says the deck integrates every sphere", "[unit]") {
  const fs::path out = scratch_dir() / "deck_sleeping";
  fs::remove_all(out);
  const auto plain = run_packbed("export liggghts --scene '" + small_scene + "' --out '" + out.string() + "'");
  REQUIRE(plain.code == 0);
  CHECK(plain.err.find("no LIGGGHTS counterpart") == std::string::npos);
  fs::remove_all(out);
  const auto r = run_packbed("export liggghts --scene '" + small_scene + "' --dem-sleeping --out '" + out.string() + "'");
  REQUIRE(r.code == 0);
  CHECK(r.err.find("dem.sleeping has no LIGGGHTS counterpart") != std::string::npos);
  CHECK(fs::exists(out / "in.packbed"));
  fs::remove_all(out);
}
