// `packbed --method drop --out DIR` end to end: the named files and report keys, determinism, and the
// invariants of what was written (every sphere inside the container, no overlaps).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/packing_io.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_scene = packbed::testing::small_b_scene;

fs::path pack_into(const std::string& name, const std::string& extra = "") {
  const fs::path dir = scratch_dir() / name;
  fs::remove_all(dir);
  const auto r = run_packbed("--method drop --scene '" + small_scene + "' " + extra + " --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("bulk porosity") != std::string::npos);
  return dir;
}

}  // namespace

TEST_CASE("drop run writes the named files and report keys", "[regression]") {
  const fs::path dir = pack_into("run");
  for (const char* f : {"particles.csv", "particles.dump", "particles.vtk", "report.json", "profile.csv",
                        "rdf.csv", "profile.svg", "rdf.svg", "slice.svg"})
    CHECK(fs::exists(dir / f));
  CHECK(slurp(dir / "particles.csv").rfind("x,y,z,r\n", 0) == 0);
  CHECK(slurp(dir / "profile.csv").rfind("distance_m,porosity", 0) == 0);

  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  CHECK(report["method"] == "drop");
  CHECK(report["particles"] == 1500);
  CHECK(report["seed"] == 3);
  CHECK(report["timing"]["pack_s"].get<double>() > 0);
  CHECK(report["scene"]["container"]["diameter"].get<double>() == Approx(0.030));
  const double mean = report["porosity"]["bulk"]["mean"], std = report["porosity"]["bulk"]["std"];
  // A loose random packing in a narrow container: well above random close packing, below 0.6.
  CHECK(mean > 0.36);
  CHECK(mean < 0.60);
  CHECK(std >= 0);
  REQUIRE(report["porosity"]["windows"].size() == 3);
  double sum = 0;
  for (const auto& w : report["porosity"]["windows"]) {
    CHECK(w["z_max"].get<double>() - w["z_min"].get<double>() == Approx(0.008));
    sum += w["porosity"].get<double>();
  }
  CHECK(sum / 3 == Approx(mean).epsilon(1e-12));
  CHECK(report["porosity"]["cells"].size() == 2);
  CHECK(report["drop"]["placed"] == 1500);
  // Resolution settles a DEM time step for this scene (see `check`), which a drop run never uses.
  const auto check = run_packbed("check --scene '" + small_scene + "'");
  CHECK(check.err.find("assumed: dem.dt") != std::string::npos);
  REQUIRE(report["assumptions"].is_array());
  for (const auto& a : report["assumptions"]) CHECK(a.get<std::string>().rfind("dem", 0) != 0);
  REQUIRE(report["warnings"].is_array());

  // What was written is a valid packing: inside the container, clear of the tube, no overlaps.
  const packbed::Packing p = packbed::read_packing((dir / "particles.csv").string());
  REQUIRE(p.size() == 1500);
  const double R = 0.015;  // one volume-less insert: D' = D/3, the tube at D'/2 = 5 mm
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radii[i], rho = std::hypot(p.centres(0, i), p.centres(1, i));
    CHECK(rho + r <= R * (1 + 1e-9));
    CHECK(std::abs(rho - 0.005) >= r * (1 - 1e-9));
    CHECK(p.centres(2, i) >= r * (1 - 1e-9));
  }
}

TEST_CASE("the same seed writes the same particles, another seed does not", "[regression]") {
  const std::string a = slurp(pack_into("seed_a") / "particles.csv");
  const std::string b = slurp(pack_into("seed_b") / "particles.csv");
  const std::string c = slurp(pack_into("seed_c", "--seed 4") / "particles.csv");
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("analyse reads back a packing and reproduces the packer's porosity", "[regression]") {
  const fs::path dir = pack_into("for_analyse");
  const fs::path out = scratch_dir() / "analysed";
  fs::remove_all(out);
  const auto r = run_packbed("analyse '" + (dir / "particles.dump").string() + "' --scene '" + small_scene +
                             "' --out '" + out.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto packed = nlohmann::json::parse(slurp(dir / "report.json"));
  const auto analysed = nlohmann::json::parse(slurp(out / "report.json"));
  CHECK(analysed["porosity"]["bulk"]["mean"].get<double>() ==
        Approx(packed["porosity"]["bulk"]["mean"].get<double>()).epsilon(1e-9));
  CHECK(analysed["particles"] == 1500);
}

TEST_CASE("an unknown method is an input error and writes nothing", "[regression]") {
  // drop+dem (a drop bed relaxed by DEM) was measured, found not worth its cost, and removed.
  for (const char* method : {"sph", "drop+dem"}) {
    const fs::path dir = scratch_dir() / "bad_method";
    fs::remove_all(dir);
    const auto r = run_packbed(std::string("--method ") + method + " --scene '" + small_scene + "' --out '" +
                               dir.string() + "'");
    INFO(method);
    CHECK(r.code == 2);
    CHECK(r.err.find("--method") != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
}
