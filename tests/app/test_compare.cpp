// `packbed compare`: the table's arithmetic on hand-made entries, and end to end on a tiny scene, where
// every number in compare.csv must be the number of the individual run (pack_and_analyse in-process).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/compare_table.hpp"
#include "app/pack_run.hpp"
#include "app/scene_options.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using namespace packbed;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;
using packbed::testing::split_csv_line;

namespace {

// 25 mm cylinder, one volume-less insert, 700 spheres of 3 mm: a bed of about 20 mm, two 4 mm windows.
std::string tiny_scene(const std::string& extra = "") {
  return packbed::testing::tiny_scene_file("compare_tiny", "[inserts]\ncount = 1\n" + extra);
}

// compare.csv as one map column -> value per row, keyed by method.
std::map<std::string, std::map<std::string, std::string>> read_table(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    REQUIRE(f.size() == header.size());
    for (std::size_t k = 0; k < f.size(); ++k) rows[f[0]][header[k]] = f[k];
  }
  return rows;
}

CompareEntry entry(const std::string& method, double porosity, double pack_s, std::vector<CompareCell> cells) {
  CompareEntry e;
  e.method = method;
  e.ran = true;
  e.particles = 100;
  e.porosity_mean = porosity;
  e.porosity_std = 0.001;
  e.pack_s = pack_s;
  e.analyse_s = 0.5;
  e.cells = std::move(cells);
  return e;
}

}  // namespace

TEST_CASE("compare table: errors and speed-ups are against dem wherever it stands", "[unit]") {
  const std::vector<CompareEntry> entries = {
      entry("drop", 0.42, 0.5, {{"annulus 1", 0.45, true}, {"annulus 2", 0.41, true}}),
      skipped_entry("liggghts", "skipped: not installed"),
      entry("dem", 0.40, 50.0, {{"annulus 1", 0.42, true}, {"annulus 2", 0.40, true}})};
  const CompareTable t = make_compare_table(entries);
  REQUIRE(t.reference == "dem");
  REQUIRE(t.rows.size() == 3);
  const CompareRow& drop = t.rows[0];
  CHECK_FALSE(drop.is_reference);
  CHECK(drop.error_abs == Approx(0.02));
  CHECK(drop.error_rel == Approx(0.05));
  CHECK(drop.speedup == Approx(100.0));
  CHECK(drop.max_cell_error_abs == Approx(0.03));
  CHECK_FALSE(t.rows[1].entry.ran);
  CHECK(t.rows[2].is_reference);
  CHECK(t.rows[2].error_abs == 0.0);
  CHECK(t.rows[2].speedup == 1.0);
  CHECK(t.cell_names == std::vector<std::string>{"annulus 1", "annulus 2"});

  std::ostringstream csv, md, text;
  write_compare_csv(csv, t);
  write_compare_markdown(md, t);
  write_compare_text(text, t);
  CHECK(csv.str().rfind("method,status,reference,particles,porosity_mean,porosity_std,error_abs,error_rel,", 0) == 0);
  CHECK(csv.str().find("liggghts,skipped,0,") != std::string::npos);
  CHECK(md.str().find("| dem (ref) |") != std::string::npos);
  CHECK(text.str().find("skipped: not installed") != std::string::npos);
}

TEST_CASE("compare table: without dem the first method that ran is the reference", "[unit]") {
  const CompareTable t = make_compare_table({skipped_entry("liggghts", "n/a"), entry("drop", 0.45, 0.2, {})});
  CHECK(t.reference == "drop");
  CHECK(t.rows[1].is_reference);
  CHECK(make_compare_table({skipped_entry("liggghts", "n/a")}).reference.empty());
}

TEST_CASE("packbed compare on a tiny scene reports exactly the numbers of the individual run", "[regression]") {
  const std::string scene_file = tiny_scene();
  const fs::path dir = scratch_dir() / "compare_out";
  fs::remove_all(dir);
  const auto r = run_packbed("compare --scene '" + scene_file + "' --methods drop --threads 1 --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("drop (ref)") != std::string::npos);
  for (const char* f : {"compare.csv", "compare.md", "profiles.svg", "drop/report.json", "drop/particles.csv"})
    CHECK(fs::exists(dir / f));

  SceneOptions options;
  options.scene_file = scene_file;
  const PackRun run = pack_and_analyse(load_scene(options), "drop", 1, nullptr);

  auto rows = read_table(dir / "compare.csv");
  REQUIRE(rows.count("drop") == 1);
  auto& drop = rows["drop"];
  CHECK(drop["status"] == "ran");
  CHECK(drop["reference"] == "1");
  CHECK(std::stoll(drop["particles"]) == static_cast<long long>(run.packing.size()));
  // 17 significant digits in the CSV: the same doubles, not merely close ones.
  CHECK(std::stod(drop["porosity_mean"]) == Approx(run.analysis.bulk_mean).epsilon(1e-14));
  CHECK(std::stod(drop["porosity_std"]) == Approx(run.analysis.bulk_std).epsilon(1e-14));
  REQUIRE(run.analysis.cells.size() == 2);
  for (const CellPorosity& c : run.analysis.cells)
    CHECK(std::stod(drop["cell:" + c.cell.name]) == Approx(c.porosity).epsilon(1e-14));

  // The run written into DIR/drop is the one in the table.
  const auto report = nlohmann::json::parse(slurp(dir / "drop" / "report.json"));
  CHECK(report["porosity"]["bulk"]["mean"].get<double>() == std::stod(drop["porosity_mean"]));
  CHECK(slurp(dir / "profiles.svg").find("<polyline") != std::string::npos);
}

TEST_CASE("packbed compare rejects a bad method list and writes nothing", "[regression]") {
  const fs::path dir = scratch_dir() / "compare_bad";
  fs::remove_all(dir);
  for (const char* methods : {"drop,mc", "drop,drop", ""}) {
    const auto r = run_packbed("compare --scene '" + tiny_scene() + "' --methods '" + methods + "' --out '" +
                               dir.string() + "'");
    CHECK(r.code == 2);
    CHECK(r.err.find("--methods") != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
}

TEST_CASE("packbed compare with dem: drop's error and speed-up are measured against dem", "[slow]") {
  const std::string scene_file = tiny_scene();
  const fs::path dir = scratch_dir() / "compare_dem";
  fs::remove_all(dir);
  const auto r = run_packbed("compare --scene '" + scene_file + "' --methods drop,dem --threads 1 --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto rows = read_table(dir / "compare.csv");
  auto& drop = rows["drop"];
  auto& dem = rows["dem"];
  CHECK(dem["reference"] == "1");
  const double e_drop = std::stod(drop["porosity_mean"]), e_dem = std::stod(dem["porosity_mean"]);
  CHECK(std::stod(drop["error_abs"]) == Approx(e_drop - e_dem));
  CHECK(std::stod(drop["error_rel"]) == Approx((e_drop - e_dem) / e_dem));
  CHECK(std::stod(drop["speedup"]) == Approx(std::stod(dem["pack_s"]) / std::stod(drop["pack_s"])));
  const auto report = nlohmann::json::parse(slurp(dir / "dem" / "report.json"));
  CHECK(report["porosity"]["bulk"]["mean"].get<double>() == e_dem);
}

TEST_CASE("packbed compare with liggghts: run from the exported deck when installed, else a noted skip", "[slow]") {
  const fs::path dir = scratch_dir() / "compare_liggghts";
  fs::remove_all(dir);
  const auto r = run_packbed("compare --scene '" + tiny_scene() + "' --methods drop,liggghts --out '" + dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto rows = read_table(dir / "compare.csv");
  REQUIRE(rows.count("liggghts") == 1);
  auto& lig = rows["liggghts"];
  if (lig["status"] == "skipped") {
    CHECK(r.err.find("liggghts skipped") != std::string::npos);  // the note on stderr ...
    CHECK(!lig["note"].empty());                                 // ... and in the table
    CHECK_FALSE(fs::exists(dir / "liggghts"));
  } else {
    CHECK(lig["status"] == "ran");
    CHECK(fs::exists(dir / "liggghts" / "deck" / "in.packbed"));
    const auto report = nlohmann::json::parse(slurp(dir / "liggghts" / "report.json"));
    CHECK(report["porosity"]["bulk"]["mean"].get<double>() == std::stod(lig["porosity_mean"]));
    CHECK(std::stod(lig["error_abs"]) ==
          Approx(std::stod(lig["porosity_mean"]) - std::stod(rows["drop"]["porosity_mean"])));
  }
}

TEST_CASE("packbed compare: a liggghts that fails is noted and the other methods are still written", "[regression]") {
  // A stand-in `liggghts` first on PATH that exits with status 3 and writes nothing.
  const fs::path bin = scratch_dir() / "failing_liggghts";
  fs::create_directories(bin);
  std::ofstream(bin / "liggghts") << "#!/bin/sh\necho 'ERROR: stand-in' \nexit 3\n";
  fs::permissions(bin / "liggghts", fs::perms::owner_all);
  const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (bin.string() + ":" + old_path).c_str(), 1);
  const fs::path dir = scratch_dir() / "compare_liggghts_fails";
  fs::remove_all(dir);
  const auto r = run_packbed("compare --scene '" + tiny_scene() + "' --methods drop,liggghts --out '" + dir.string() + "'");
  setenv("PATH", old_path.c_str(), 1);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("exited with status 3") != std::string::npos);
  auto rows = read_table(dir / "compare.csv");
  CHECK(rows["drop"]["status"] == "ran");
  CHECK(rows["liggghts"]["status"] == "skipped");
  CHECK(rows["liggghts"]["note"].find("exited with status 3") != std::string::npos);
  CHECK(fs::exists(dir / "drop" / "report.json"));
  CHECK(slurp(dir / "liggghts" / "deck" / "liggghts.out").find("ERROR: stand-in") != std::string::npos);
}

TEST_CASE("compare table over seeds: the error's standard error and whether it is within noise", "[unit]") {
  std::vector<CompareEntry> entries = {entry("drop", 0.4500, 0.1, {}), entry("dem", 0.4100, 100, {}),
                                       entry("rigid", 0.4109, 10, {})};
  for (CompareEntry& e : entries) e.seeds = 4;
  entries[0].porosity_stderr = 0.0004;
  entries[1].porosity_stderr = 0.0003;
  entries[2].porosity_stderr = 0.0004;
  const CompareTable t = make_compare_table(entries);
  REQUIRE(t.reference == "dem");
  CHECK(t.rows[1].error_stderr == 0.0);  // the reference against itself
  CHECK(t.rows[0].error_stderr == Approx(0.0005).epsilon(1e-12));  // hypot(0.0004, 0.0003)
  CHECK_FALSE(t.rows[0].within_noise);  // 0.04 is 80 standard errors
  CHECK(t.rows[2].error_stderr == Approx(0.0005).epsilon(1e-12));
  CHECK(t.rows[2].within_noise);  // 0.0009 below 2 x 0.0005
  std::ostringstream text;
  write_compare_text(text, t);
  CHECK(text.str().find("+0.0009 ± 0.0005 (within noise)") != std::string::npos);
  CHECK(text.str().find("+0.0400 ± 0.0005") != std::string::npos);
}

TEST_CASE("packbed compare --repeat 3: the seeds' statistics in the table, every seed's run written", "[regression]") {
  const fs::path dir = scratch_dir() / "compare_repeat";
  fs::remove_all(dir);
  const auto r = run_packbed("compare --scene '" + tiny_scene() + "' --methods drop --repeat 3 --threads 2 --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto rows = read_table(dir / "compare.csv");
  auto& drop = rows["drop"];
  CHECK(drop["seeds"] == "3");
  const auto report = nlohmann::json::parse(slurp(dir / "drop" / "report.json"));
  const nlohmann::json& e = report["porosity"]["ensemble"];
  CHECK(std::stod(drop["porosity_mean"]) == e["mean"].get<double>());
  CHECK(std::stod(drop["porosity_std"]) == e["std"].get<double>());
  CHECK(std::stod(drop["porosity_stderr"]) == e["stderr"].get<double>());
  for (int seed : {6, 7}) {  // the tiny scene's seed is 5
    const auto other = nlohmann::json::parse(slurp(dir / ("drop_seed_" + std::to_string(seed)) / "report.json"));
    CHECK(other["seed"] == seed);
  }
}
