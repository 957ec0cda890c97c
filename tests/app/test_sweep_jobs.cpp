// `packbed sweep --emit-jobs / --collect`: the emitted jobs run by a local stand-in for the scheduler
// (parallel.sh: GNU parallel when installed, else its plain loop) and collected give the same table as
// a direct sweep of the same grid; a missing run is named; LIGGGHTS jobs run their deck and analyse
// the dump; bad combinations are input errors with nothing written.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;
using packbed::testing::split_csv_line;

namespace {

std::string tiny_scene() { return packbed::testing::tiny_scene_file("jobs_tiny"); }

std::vector<std::string> lines(const std::string& text) { return packbed::testing::text_lines(text); }

// sweep.csv rows with the two wall-time columns (pack_s, analyse_s) blanked.
std::vector<std::vector<std::string>> rows_without_timing(const fs::path& csv) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines(slurp(csv))) {
    std::vector<std::string> f = split_csv_line(line);
    REQUIRE(f.size() == 25);
    f[17] = f[18] = "";
    rows.push_back(f);
  }
  return rows;
}

// Runs DIR/parallel.sh with `path_prefix` in front of PATH; the exit status.
int run_jobs(const fs::path& dir, const std::string& path_prefix = "") {
  const std::string command = std::string("PACKBED='") + PACKBED_BINARY + "' " +
                              (path_prefix.empty() ? "" : "PATH='" + path_prefix + "':\"$PATH\" ") + "sh '" +
                              (dir / "parallel.sh").string() + "' >'" + (scratch_dir() / "jobs.log").string() +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write_script(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_all, fs::perm_options::add);
}

}  // namespace

TEST_CASE("sweep jobs: emitted, run and collected they give the direct sweep's table, a missing run is named",
          "[regression]") {
  const std::string grid = "sweep --scene '" + tiny_scene() + "' --inserts 0..1 --plates 0 --method drop";
  const fs::path direct = scratch_dir() / "jobs_direct", dir = scratch_dir() / "jobs_emitted";
  fs::remove_all(direct);
  fs::remove_all(dir);
  REQUIRE(run_packbed(grid + " --out '" + direct.string() + "'").code == 0);

  const auto emitted = run_packbed(grid + " --emit-jobs '" + dir.string() + "'");
  INFO(emitted.err);
  REQUIRE(emitted.code == 0);
  CHECK_FALSE(fs::exists(dir / "sweep.csv"));  // nothing packed
  for (const char* f : {"scenes/i0_p0.toml", "scenes/i1_p0.toml", "slurm.sh", "parallel.sh", "sweep_jobs.json"})
    CHECK(fs::exists(dir / f));
  const std::vector<std::string> jobs = lines(slurp(dir / "jobs.txt"));
  REQUIRE(jobs.size() == 2);
  CHECK(jobs[1].find("--scene scenes/i1_p0.toml --method drop --threads 1 --out runs/i1_p0_drop") != std::string::npos);
  CHECK(jobs[0].find(dir.string()) == std::string::npos);  // relative: the folder can be copied
  const std::string slurm = slurp(dir / "slurm.sh");
  CHECK(slurm.find("#SBATCH --array=0-1\n") != std::string::npos);
  CHECK(slurm.find("SLURM_ARRAY_TASK_ID") != std::string::npos);

  REQUIRE(run_jobs(dir) == 0);
  CHECK(fs::exists(dir / "runs/i0_p0_drop/report.json"));
  const auto collected = run_packbed("sweep --collect '" + dir.string() + "'");
  INFO(collected.err);
  REQUIRE(collected.code == 0);
  const auto direct_rows = rows_without_timing(direct / "sweep.csv");
  REQUIRE(direct_rows.size() == 3);
  CHECK(rows_without_timing(dir / "sweep.csv") == direct_rows);  // same designs, porosities to the last digit
  CHECK(nlohmann::json::parse(slurp(dir / "sweep.json"))["missing"].empty());

  // A rerun of the scripts skips what is finished; a run lost is named and the rest still written.
  const std::string report = slurp(dir / "runs/i0_p0_drop/report.json");
  REQUIRE(run_jobs(dir) == 0);
  CHECK(slurp(dir / "runs/i0_p0_drop/report.json") == report);
  fs::remove_all(dir / "runs/i1_p0_drop");
  const auto partial = run_packbed("sweep --collect '" + dir.string() + "'");
  CHECK(partial.code == 5);
  CHECK(partial.err.find("missing i1_p0_drop") != std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "sweep.json"));
  CHECK(summary["missing"] == nlohmann::json::array({"i1_p0_drop"}));
  const auto partial_rows = rows_without_timing(dir / "sweep.csv");
  REQUIRE(partial_rows.size() == 2);
  std::vector<std::string> kept = partial_rows[1], was = direct_rows[1];
  CHECK(kept[5] == "1");  // i0_p0, now the only one ranked
  kept[5] = was[5] = "";
  CHECK(kept == was);

  // --out puts the tables elsewhere and leaves the folder's alone.
  const fs::path elsewhere = scratch_dir() / "jobs_tables";
  fs::remove_all(elsewhere);
  CHECK(run_packbed("sweep --collect '" + dir.string() + "' --out '" + elsewhere.string() + "'").code == 5);
  CHECK(fs::exists(elsewhere / "sweep.md"));
}

TEST_CASE("sweep jobs: LIGGGHTS jobs run the exported deck under mpirun, then analyse its dump", "[regression]") {
  const fs::path dir = scratch_dir() / "jobs_liggghts", bin = scratch_dir() / "fake_bin";
  fs::remove_all(dir);
  fs::create_directories(bin);
  const auto emitted = run_packbed("sweep --scene '" + tiny_scene() + "' --inserts 1 --plates 0 --method drop,liggghts "
                                   "--threads 2 --emit-jobs '" + dir.string() + "'");
  INFO(emitted.err);
  REQUIRE(emitted.code == 0);
  CHECK(fs::exists(dir / "decks/i1_p0/in.packbed"));
  const std::vector<std::string> jobs = lines(slurp(dir / "jobs.txt"));
  REQUIRE(jobs.size() == 2);
  CHECK(jobs[1].find("(cd decks/i1_p0 && mpirun -np 2 \"${LIGGGHTS:-liggghts}\" -in in.packbed)") != std::string::npos);
  CHECK(jobs[1].find("analyse decks/i1_p0/packing.dump --scene scenes/i1_p0.toml --out runs/i1_p0_liggghts") !=
        std::string::npos);
  CHECK(slurp(dir / "slurm.sh").find("#SBATCH --cpus-per-task=2") != std::string::npos);
  // Stand-ins: mpirun drops "-np N"; this "LIGGGHTS" pours the drop job's bed as its dump.
  write_script(bin / "mpirun", "#!/bin/sh\nshift 2\nexec \"$@\"\n");
  write_script(bin / "liggghts", "#!/bin/sh\n[ \"$1 $2\" = \"-in in.packbed\" ] || exit 9\n"
                                 "cp ../../runs/i1_p0_drop/particles.dump packing.dump\n");
  REQUIRE(run_jobs(dir, bin.string()) == 0);
  const auto collected = run_packbed("sweep --collect '" + dir.string() + "'");
  INFO(collected.err);
  REQUIRE(collected.code == 0);
  const auto rows = rows_without_timing(dir / "sweep.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][3] == "drop");
  CHECK(rows[2][3] == "liggghts");
  CHECK(rows[2][4] == "ok");
  CHECK(std::stod(rows[2][7]) == Approx(std::stod(rows[1][7])).margin(1e-6));  // the same spheres
}

TEST_CASE("sweep jobs: bad combinations and foreign folders are input errors with nothing written", "[regression]") {
  const fs::path dir = scratch_dir() / "jobs_bad", foreign = scratch_dir() / "jobs_foreign";
  fs::remove_all(dir);
  fs::remove_all(foreign);
  const auto both = run_packbed("sweep --scene '" + tiny_scene() + "' --inserts 0..1 --emit-jobs '" + dir.string() +
                                "' --collect '" + dir.string() + "'");
  CHECK(both.code == 2);
  CHECK(both.err.find("--emit-jobs") != std::string::npos);
  CHECK(lines(both.err).size() == 1);
  CHECK_FALSE(fs::exists(dir));

  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "not a sweep\n";
  const auto not_emitted = run_packbed("sweep --collect '" + foreign.string() + "'");
  CHECK(not_emitted.code == 2);
  CHECK(not_emitted.err.find("--collect") != std::string::npos);
  CHECK(not_emitted.err.find("--emit-jobs") != std::string::npos);
  CHECK(fs::directory_iterator(foreign)->path().filename() == "notes.txt");
  CHECK(std::distance(fs::directory_iterator(foreign), fs::directory_iterator()) == 1);

  const auto grid_with_collect = run_packbed("sweep --collect '" + foreign.string() + "' --inserts 0..2");
  CHECK(grid_with_collect.code == 2);
  CHECK(grid_with_collect.err.find("--inserts") != std::string::npos);
  const auto liggghts_here = run_packbed("sweep --scene '" + tiny_scene() + "' --method liggghts --out '" + dir.string() + "'");
  CHECK(liggghts_here.code == 2);
  CHECK(liggghts_here.err.find("--method") != std::string::npos);
  const auto over_foreign = run_packbed("sweep --scene '" + tiny_scene() + "' --emit-jobs '" + foreign.string() + "'");
  CHECK(over_foreign.code == 2);
  CHECK(over_foreign.err.find("--emit-jobs") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("sweep jobs with --repeat: each job pours the seeds and the collected table is the direct one",
          "[regression]") {
  const std::string grid = "sweep --scene '" + tiny_scene() + "' --inserts 0..1 --plates 0 --method drop --repeat 2";
  const fs::path direct = scratch_dir() / "jobs_repeat_direct", dir = scratch_dir() / "jobs_repeat";
  fs::remove_all(direct);
  fs::remove_all(dir);
  REQUIRE(run_packbed(grid + " --out '" + direct.string() + "'").code == 0);
  REQUIRE(run_packbed(grid + " --emit-jobs '" + dir.string() + "'").code == 0);
  CHECK(lines(slurp(dir / "jobs.txt"))[0].find("--repeat 2 --out runs/i0_p0_drop") != std::string::npos);
  REQUIRE(run_jobs(dir) == 0);
  const auto collected = run_packbed("sweep --collect '" + dir.string() + "'");
  INFO(collected.err);
  REQUIRE(collected.code == 0);
  const auto rows = rows_without_timing(dir / "sweep.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][21] == "2");  // seeds
  CHECK(rows == rows_without_timing(direct / "sweep.csv"));
}
