// `packbed slice FILE` end to end: slice.svg at mid-bed (the analysis's bed span) or at --z, and bad
// input (a height outside the container, a missing file) refused with exit 2 and nothing written.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/number_text.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_scene = packbed::testing::small_b_scene;

// small_b packed by drop once for the whole file.
const fs::path& packed_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch_dir() / "slice_bed";
    fs::remove_all(d);
    const auto r = run_packbed("--method drop --scene '" + small_scene + "' --out '" + d.string() + "'");
    INFO(r.err);
    REQUIRE(r.code == 0);
    return d;
  }();
  return dir;
}

packbed::testing::BinaryRun slice(const std::string& file, const fs::path& out, const std::string& extra) {
  fs::remove_all(out);
  return run_packbed("slice '" + file + "' --scene '" + small_scene + "' --out '" + out.string() + "' " + extra);
}

}  // namespace

TEST_CASE("slice: mid-bed by default, from the analysis's bed span; --z sets the height", "[regression]") {
  const fs::path bed = packed_run();
  REQUIRE(fs::exists(bed / "slice.svg"));
  const auto report = nlohmann::json::parse(slurp(bed / "report.json"));
  const double mid = 0.5 * (report["porosity"]["bed"]["z_min"].get<double>() + report["porosity"]["bed"]["z_max"].get<double>());
  const std::string mid_text = "z = " + packbed::number_text(mid * 1e3, 4) + " mm (mid-bed)";
  CHECK(slurp(bed / "slice.svg").find(mid_text) != std::string::npos);

  const fs::path out = scratch_dir() / "slice_mid";
  const auto r = slice((bed / "particles.csv").string(), out, "");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("slice at " + mid_text) != std::string::npos);
  const std::string svg = slurp(out / "slice.svg");
  CHECK(svg.find(mid_text) != std::string::npos);
  CHECK(svg.find("<circle class=\"disc\"") != std::string::npos);

  const auto at = slice((bed / "particles.csv").string(), out, "--z 0.012 --angle 30");
  INFO(at.err);
  REQUIRE(at.code == 0);
  const std::string svg_at = slurp(out / "slice.svg");
  CHECK(svg_at.find("z = 12 mm,") != std::string::npos);
  CHECK(svg_at.find("at 30 deg") != std::string::npos);
}

TEST_CASE("slice: a height outside the container or a missing file is exit 2 and writes nothing", "[regression]") {
  const fs::path bed = packed_run(), out = scratch_dir() / "slice_bad";
  for (const char* z : {"0.2", "-0.001", "nan"}) {
    INFO("--z " << z);
    const auto r = slice((bed / "particles.csv").string(), out, std::string("--z ") + z);
    CHECK(r.code == 2);
    CHECK(r.err.find("--z") != std::string::npos);
    CHECK(r.err.find("outside the container") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  const std::string missing = (scratch_dir() / "no_such_packing.csv").string();
  const auto r = slice(missing, out, "--z 0.01");
  CHECK(r.code == 2);
  CHECK(r.err.find(missing) != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // Nothing left beside the target either (no stage directory).
  for (const auto& entry : fs::directory_iterator(scratch_dir()))
    CHECK(entry.path().filename().string().find(".slice_bad") == std::string::npos);
}
