// The cases of issue 11, each a regression test: what can be known before packing is an error (exit 2,
// the key named, nothing written) before anything is packed; what fails after packing keeps the
// packing; --out is checked up front and written all or nothing.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_b = packbed::testing::small_b_scene;

fs::path fresh(const std::string& name) {
  const fs::path p = scratch_dir() / name;
  fs::remove_all(p);
  return p;
}

// Exit 2 with the key first on the error line, nothing packed and `out` (if any) not created.
void check_refused(const std::string& args, const std::string& key, const fs::path& out = {}) {
  const auto r = run_packbed(args);
  INFO(args << "\n" << r.err);
  CHECK(r.code == 2);
  CHECK(r.err.find("packbed: error: " + key + ":") != std::string::npos);
  CHECK(r.out.find("packed") == std::string::npos);
  if (!out.empty()) CHECK_FALSE(fs::exists(out));
}

fs::path scene_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p) << text;
  return p;
}

// No stage or temporary left beside the outputs.
int leftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    n += name.find(".stage-") != std::string::npos || name.find(".tmp") != std::string::npos;
  }
  return n;
}

}  // namespace

TEST_CASE("A bed that cannot fit or cannot be analysed is refused before packing", "[regression]") {
  const fs::path out = fresh("refused");
  // 5,000 spheres in small_b's 80 mm tube: about 173 mm of bed.
  check_refused("--scene '" + small_b + "' --particles 5000 --out '" + out.string() + "'", "particles.count", out);
  // 3,000 spheres in preset b: 6.5 mm of bed against 30 mm windows; the message gives no reversed range.
  const auto r = run_packbed("--preset b --particles 3000 --out '" + out.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("analysis.window_height") != std::string::npos);
  CHECK(r.err.find("nothing above the floor margin") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  check_refused("--method dem --scene '" + small_b + "' --particles 50", "analysis.window_height");
  check_refused("check --preset b --particles 3000", "analysis.window_height");  // check says it too
  // A sweep whose every design is too short stops before packing, writing nothing.
  check_refused("sweep --preset b --particles 3000 --inserts 0..1 --out '" + out.string() + "'",
                "analysis.window_height", out);
}

TEST_CASE("Counts and sizes and containers are bounded and finite", "[regression]") {
  check_refused("--particles 9223372036854775807", "particles.count");
  const std::string sizes = "[particles]\nsizes = [{ diameter = 0.003, fraction = 1.0 }]\n";
  check_refused("check --scene '" + scene_file("count.toml", sizes + "count = 1000000000000\n").string() + "'",
                "particles.count");
  check_refused("check --scene '" + scene_file("mass.toml", sizes + "mass = 1e300\n").string() + "'", "particles.mass");
  check_refused("check --scene '" + scene_file("inf.toml", "[container]\nheight = inf\n").string() + "'",
                "container.height");
  check_refused("check --particle-diameter 1e30", "particles.sizes");
  check_refused("check --particle-diameter inf", "particles.sizes[0].diameter");
  check_refused("check --container-diameter 1e30", "container.diameter");
  check_refused("check --friction inf", "contact.particle_particle.friction");
  // Bounds that keep the analysis and the pour finite.
  check_refused("check --scene '" + scene_file("windows.toml", sizes + "[analysis]\nwindow_count = 1000000000\n").string() + "'",
                "analysis.window_count");
  check_refused("check --scene '" + scene_file("mc.toml", sizes + "[analysis]\nmc_points = 9223372036854775807\n").string() + "'",
                "analysis.mc_points");
  check_refused("check --scene '" + scene_file("bin.toml", sizes + "[analysis]\nprofile_bin = 1e-300\n").string() + "'",
                "analysis.profile_bin");
  check_refused("check --scene '" + scene_file("dt.toml", sizes + "[dem]\ndt = 1e-300\n").string() + "'", "dem.max_time");
}

TEST_CASE("Seeds and thread counts out of range are rejected, not wrapped", "[regression]") {
  check_refused("check --seed -1", "--seed");
  check_refused("check --seed 99999999999999999999999", "--seed");
  check_refused("check --seed 18446744073709551616", "--seed");
  const auto max = run_packbed("check --seed 18446744073709551615");
  CHECK(max.code == 0);
  CHECK(max.out.find("seed = 18446744073709551615") != std::string::npos);
  const auto t = run_packbed("--threads -1");
  CHECK(t.code == 2);
  CHECK(t.err.size() < 120);  // the range, not a 309-digit bound
  CHECK(t.err.find("1024") != std::string::npos);
}

TEST_CASE("Dump atom counts that are negative or huge are named as such", "[regression]") {
  for (const char* count : {"-5", "1e300", "2.5"}) {
    const fs::path dump = scene_file("bad.dump", std::string("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n") + count +
                                                     "\nITEM: ATOMS id x y z radius\n1 0 0 0.001 0.001\n");
    const auto r = run_packbed("analyse '" + dump.string() + "'");
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("number of atoms must be a whole number") != std::string::npos);
  }
}

TEST_CASE("Every command checks its --out before packing", "[regression]") {
  const fs::path dir = fresh("outs");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x\n";
  fs::create_directories(dir / "foreign");
  std::ofstream(dir / "foreign" / "mine.txt") << "x\n";
  const std::string scene = "--scene '" + small_b + "' ";
  for (const fs::path& bad : {dir / "file", dir / "file" / "below", dir / "foreign", fs::path("/proc/packbed_out")}) {
    const std::string out = " --out '" + bad.string() + "'";
    check_refused("--method dem " + scene + out, "--out");  // a dem pour would take seconds: refused at once
    check_refused("check " + scene + out, "--out");
    check_refused("compare " + scene + "--methods drop" + out, "--out");
    check_refused("export liggghts " + scene + out, "--out");
    check_refused("sweep " + scene + "--inserts 0" + out, "--out");
  }
  CHECK(slurp(dir / "foreign" / "mine.txt") == "x\n");
  CHECK(leftovers(dir) == 0);
}

TEST_CASE("A run replaces its own earlier output whole and refuses another command's", "[regression]") {
  const fs::path out = fresh("replace");
  const std::string scene = "--scene '" + small_b + "'";
  REQUIRE(run_packbed("--method drop " + scene + " --out '" + out.string() + "'").code == 0);
  std::ofstream(out / "stale.txt") << "from before\n";
  REQUIRE(run_packbed("--method drop " + scene + " --seed 4 --out '" + out.string() + "'").code == 0);
  CHECK_FALSE(fs::exists(out / "stale.txt"));  // the directory was replaced, not written into
  CHECK(nlohmann::json::parse(slurp(out / "report.json"))["seed"] == 4);
  CHECK(leftovers(out.parent_path()) == 0);
  // analyse into the pack run's directory would mix two runs' files: refused.
  const auto r = run_packbed("analyse '" + (out / "particles.csv").string() + "' " + scene + " --out '" + out.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("--out") != std::string::npos);
  CHECK(fs::exists(out / "particles.dump"));
}

TEST_CASE("A write that fails names the file and leaves nothing", "[regression]") {
  // A file size limit of 16 KiB makes particles.csv of 1,500 spheres fail as a full disk would.
  const fs::path out = fresh("full");
  const std::string command = std::string("(ulimit -f 32; '") + PACKBED_BINARY + "' --method drop --scene '" + small_b +
                              "' --out '" + out.string() + "' > /dev/null 2> '" + (scratch_dir() / "full.err").string() + "')";
  const int status = std::system(command.c_str());
  const std::string err = slurp(scratch_dir() / "full.err");
  INFO(err);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK(err.find("write failed") != std::string::npos);
  CHECK(err.find("particles.") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(leftovers(out.parent_path()) == 0);
}

TEST_CASE("SIGTERM during a run leaves no output and no stage", "[regression]") {
  // Preset b takes seconds to pack: the signal arrives before the run ends (the stage's own removal
  // on a signal is tested in tests/core/output_dir_test.cpp).
  const fs::path out = fresh("term");
  const std::string command = std::string("'") + PACKBED_BINARY + "' --method drop --preset b --out '" + out.string() +
                              "' > /dev/null 2>&1 & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo $? > '" +
                              (scratch_dir() / "term.code").string() + "'";
  std::system(command.c_str());
  CHECK(slurp(scratch_dir() / "term.code") == "143\n");  // ended by the signal (128 + 15)
  CHECK_FALSE(fs::exists(out));
  CHECK(leftovers(out.parent_path()) == 0);
}

TEST_CASE("A bed shorter than predicted is written with a report of what failed", "[regression]") {
  // 600 spheres of 3 mm in a 30 mm tube: a bed of 21.8 mm expected at packing fraction 0.55, which
  // leaves 11.3 mm above the 9 mm floor margin once the largest radius is off, so an 11.2 mm window
  // passes the check; the real level (the lowest column top) leaves 10.3 mm.
  const fs::path scene = scene_file("short.toml",
                                    "seed = 2\n[container]\ndiameter = 0.03\nheight = 0.08\n"
                                    "[particles]\nsizes = [{ diameter = 0.003, fraction = 1.0 }]\ncount = 600\n"
                                    "[analysis]\nwindow_height = 0.0112\nwindow_count = 1\n");
  const fs::path out = fresh("short");
  const auto r = run_packbed("--method drop --scene '" + scene.string() + "' --out '" + out.string() + "'");
  INFO(r.err);
  CHECK(r.code == 3);
  CHECK(r.err.find("analysis failed after packing") != std::string::npos);
  // Said before the pour too: at packing fraction 0.64 the bed is 18.7 mm, 8.2 mm above the margin.
  const std::size_t warned = r.err.find("a dense pour may be too short to analyse");
  CHECK(warned != std::string::npos);
  CHECK(warned < r.err.find("analysis failed after packing"));
  for (const char* f : {"particles.csv", "particles.dump", "particles.vtk", "report.json"}) CHECK(fs::exists(out / f));
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  CHECK(report["analysis_failed"].get<std::string>().find("analysis.window_height") != std::string::npos);
  CHECK(report["particles"] == 600);
  CHECK_FALSE(report.contains("porosity"));  // no number is made up
}

TEST_CASE("A dem pour that does not finish is an error and its packing is written", "[regression]") {
  const fs::path scene = scene_file("unsettled.toml", slurp(small_b) + "\n[dem]\nmax_time = 0.002\n");
  const fs::path out = fresh("unsettled");
  const auto r = run_packbed("--method dem --threads 1 --scene '" + scene.string() + "' --out '" + out.string() + "'");
  INFO(r.err);
  CHECK((r.code == 3 || r.code == 4));  // fell short; and unless enough spheres landed, not analysable
  CHECK(r.err.find("pour incomplete") != std::string::npos);
  CHECK(fs::exists(out / "particles.csv"));
  CHECK(nlohmann::json::parse(slurp(out / "report.json")).contains("pour_incomplete"));
}

TEST_CASE("A bed tall enough even when dense gets no warning that it may be too short", "[unit]") {
  // b_screen's 20,000 spheres: about 34 mm at packing fraction 0.64, 23 mm above the floor margin
  // for 10 mm windows. Half of them (10,000) make 18.6 mm, 8.0 mm above it: warned.
  const std::string b_screen = std::string(PACKBED_SOURCE_DIR) + "/data/scenes/b_screen.toml";
  const auto full = run_packbed("check --scene '" + b_screen + "'");
  CHECK(full.code == 0);
  CHECK(full.err.find("may be too short") == std::string::npos);
  const auto half = run_packbed("check --scene '" + b_screen + "' --particles 10000");
  CHECK(half.code == 0);
  CHECK(half.err.find("analysis.window_height: 10000 particles make a bed about 18.55 mm high (at packing "
                      "fraction 0.64)") != std::string::npos);
}
