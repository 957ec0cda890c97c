// `packbed sweep`: grid parsing, ranking and gains on hand-made records, Spearman's rho against hand
// computations (ties included), and end to end: resume recomputes only what is missing and gives the
// same table; designs the geometry cannot hold are reported, not fatal.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/rank_correlation.hpp"
#include "app/sweep_grid.hpp"
#include "app/pack_run.hpp"
#include "app/sweep_record.hpp"
#include "app/sweep_table.hpp"
#include "core/input_error.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using namespace packbed;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;
using packbed::testing::split_csv_line;

namespace {

std::string tiny_scene() { return packbed::testing::tiny_scene_file("sweep_tiny"); }

std::vector<std::string> lines(const std::string& text) { return packbed::testing::text_lines(text); }

// The CSV with the two timing columns (pack_s, analyse_s) blanked: wall time is not reproducible.
std::vector<std::string> without_timing(const std::string& csv) {
  std::vector<std::string> out;
  const std::vector<std::string> rows = lines(csv);
  for (const std::string& row : rows) {
    std::vector<std::string> f = split_csv_line(row);
    REQUIRE(f.size() == 25);
    f[17] = f[18] = "";
    std::string joined;
    for (const std::string& x : f) joined += x + ",";
    out.push_back(joined);
  }
  return out;
}

SweepRecord record(int inserts, int plates, const std::string& method, double porosity, double permeability) {
  SweepRecord r;
  r.inserts = inserts;
  r.plates = plates;
  r.method = method;
  r.key = job_key({inserts, plates, method});
  r.preset = "b";
  r.porosity_mean = porosity;
  r.porosity_std = 0.001;
  r.permeability = permeability;
  r.dprime_over_d = 40.0 / (2 * inserts + 1);
  return r;
}

}  // namespace

TEST_CASE("sweep grid: ranges and lists of counts", "[unit]") {
  CHECK(parse_count_set("0..7", "--inserts") == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(parse_count_set("0,4,8,16", "--plates") == std::vector<int>{0, 4, 8, 16});
  CHECK(parse_count_set("8,0..2,1", "--inserts") == std::vector<int>{0, 1, 2, 8});  // sorted, no duplicates
  CHECK(parse_count_set("3", "--inserts") == std::vector<int>{3});
  for (const char* bad : {"", "a", "1,,2", "3..1", "-1", "1..", "0,4,"}) {
    INFO(bad);
    try {
      parse_count_set(bad, "--plates");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.key() == "--plates");
    }
  }
  const std::vector<std::string> allowed{"drop", "dem"};
  CHECK(parse_method_list("drop,dem", "--method", allowed) == std::vector<std::string>{"drop", "dem"});
  CHECK_THROWS_AS(parse_method_list("drop,mc", "--method", allowed), InputError);
  CHECK_THROWS_AS(parse_method_list("dem,dem", "--method", allowed), InputError);
  CHECK_THROWS_AS(parse_method_list("drop+dem", "--method", allowed), InputError);

  const std::vector<SweepJob> jobs = sweep_jobs({0, 1}, {0, 4}, {"drop", "dem"});
  REQUIRE(jobs.size() == 8);
  CHECK(job_key(jobs[0]) == "i0_p0_drop");
  CHECK(job_key(jobs[1]) == "i0_p0_dem");
  CHECK(job_key(jobs[2]) == "i0_p4_drop");
  CHECK(job_key(jobs[7]) == "i1_p4_dem");
  CHECK(job_key({std::nullopt, std::nullopt, "drop"}) == "i-_p-_drop");
}

TEST_CASE("fractional ranks share tied positions", "[unit]") {
  CHECK(fractional_ranks({10, 20, 20, 30}) == std::vector<double>{1, 2.5, 2.5, 4});
  CHECK(fractional_ranks({3, 1, 2}) == std::vector<double>{3, 1, 2});
  CHECK(fractional_ranks({5, 5, 5}) == std::vector<double>{2, 2, 2});
}

TEST_CASE("Spearman's rho against hand-computed values", "[unit]") {
  CHECK(*spearman_rank_correlation({1, 2, 3, 4}, {10, 20, 30, 40}) == Approx(1.0));
  CHECK(*spearman_rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  // Ties: ranks of b are 1, 2, 3.5, 5, 3.5; deviations from 3: a -2,-1,0,1,2, b -2,-1,0.5,2,0.5;
  // sum of products 8, sums of squares 10 and 9.5 -> rho = 8 / sqrt(95).
  CHECK(*spearman_rank_correlation({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}) == Approx(8.0 / std::sqrt(95.0)));
  // Without ties it equals 1 - 6 sum d^2 / (n (n^2 - 1)): d = 0, 1, -1, 0, 2, -2 -> sum 10, n = 6.
  CHECK(*spearman_rank_correlation({1, 2, 3, 4, 5, 6}, {0.1, 0.3, 0.2, 0.4, 0.6, 0.5}) ==
        Approx(1 - 6.0 * 4 / (6 * 35)));
  // Rank-based: a monotone distortion changes nothing.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> a(20), b(20), b3(20);
  for (int i = 0; i < 20; ++i) a[i] = u(rng), b[i] = a[i] + 0.3 * u(rng), b3[i] = std::pow(b[i], 3) - 7;
  CHECK(*spearman_rank_correlation(a, b) == Approx(*spearman_rank_correlation(a, b3)));
  CHECK_FALSE(spearman_rank_correlation({1, 2, 3}, {4, 4, 4}));  // constant: undefined
  CHECK_FALSE(spearman_rank_correlation({1}, {2}));
  CHECK_FALSE(spearman_rank_correlation({1, 2}, {1, 2, 3}));
}

TEST_CASE("sweep table: the fidelity line judges the fast method that ran against dem", "[unit]") {
  const std::vector<SweepRecord> rigid_only = {record(0, 0, "rigid", 0.39, 1.0e-8), record(0, 0, "dem", 0.38, 0.8e-8),
                                               record(3, 0, "rigid", 0.41, 1.1e-8), record(3, 0, "dem", 0.40, 0.9e-8)};
  const SweepTable t = make_sweep_table(rigid_only);
  REQUIRE(t.fidelity);
  CHECK(t.fidelity->fast == "rigid");
  CHECK(t.fidelity->reference == "dem");
  CHECK(t.fidelity->designs == 2);
  std::vector<SweepRecord> all_three = rigid_only;
  all_three.push_back(record(0, 0, "drop", 0.43, 1.0e-8));
  all_three.push_back(record(3, 0, "drop", 0.45, 1.0e-8));
  CHECK(make_sweep_table(all_three).fidelity->fast == "drop");  // the first of the method list
}

TEST_CASE("sweep table: ranks, gains over the design without inserts, screening fidelity", "[unit]") {
  std::vector<SweepRecord> records = {
      record(0, 0, "drop", 0.42, 1.0e-8), record(0, 0, "dem", 0.37, 0.8e-8),
      record(1, 0, "drop", 0.43, 1.1e-8), record(1, 0, "dem", 0.38, 0.9e-8),
      record(2, 0, "drop", 0.45, 1.3e-8), record(2, 0, "dem", 0.38, 0.8e-8)};
  SweepRecord failed = record(3, 0, "drop", 0, 0);
  failed.ok = false;
  failed.error = "plates.count: too many";
  records.push_back(failed);
  const SweepTable t = make_sweep_table(records);
  REQUIRE(t.rows.size() == 7);
  CHECK(t.rows[4].rank == 1);  // drop, 2 inserts, most porous drop design
  CHECK(t.rows[2].rank == 2);
  CHECK(t.rows[0].rank == 3);
  CHECK(t.rows[3].rank == 1);  // dem ranks on its own
  CHECK(t.rows[6].rank == 0);
  CHECK(*t.rows[4].porosity_gain == Approx(0.03));
  CHECK(*t.rows[4].permeability_gain == Approx(0.3));
  CHECK(*t.rows[0].porosity_gain == 0.0);
  CHECK_FALSE(t.rows[6].porosity_gain);
  REQUIRE(t.fidelity);
  CHECK(t.fidelity->designs == 3);
  // drop 0.42, 0.43, 0.45 -> ranks 1, 2, 3; dem 0.37, 0.38, 0.38 -> 1, 2.5, 2.5: deviations -1, 0, 1 and
  // -1, 0.5, 0.5 -> rho = 1.5 / sqrt(2 * 1.5).
  CHECK(*t.fidelity->spearman == Approx(1.5 / std::sqrt(3.0)));
  CHECK(t.fidelity->max_abs_error == Approx(0.07));
  CHECK(t.fidelity->max_error_design == "i2_p0");

  std::ostringstream csv, md;
  write_sweep_csv(csv, t);
  write_sweep_markdown(md, t);
  const std::vector<std::string> rows = lines(csv.str());
  REQUIRE(rows.size() == 8);
  CHECK(rows[0].rfind("preset,inserts,plates,method,status,rank,dprime_over_d,porosity_mean,porosity_std,", 0) == 0);
  CHECK(rows[7].find("failed") != std::string::npos);
  CHECK(md.str().find("Spearman rank correlation 0.866") != std::string::npos);
  CHECK(md.str().find("i3_p0_drop: not packed: plates.count: too many") != std::string::npos);
  const nlohmann::json j = sweep_json(t);
  CHECK(j["fidelity"]["spearman"].get<double>() == Approx(0.8660254));
  CHECK(sweep_svg(t).find("De Klerk") != std::string::npos);
}

TEST_CASE("packbed sweep resumes: only the missing design is packed and the table is the same", "[regression]") {
  const std::string scene = tiny_scene();
  const std::string grid = "sweep --scene '" + scene + "' --inserts 0..1 --plates 0,4 --method drop --threads 2";
  const fs::path a = scratch_dir() / "sweep_a", b = scratch_dir() / "sweep_b";
  fs::remove_all(a);
  fs::remove_all(b);
  const auto first = run_packbed(grid + " --out '" + a.string() + "'");
  INFO(first.err);
  REQUIRE(first.code == 0);
  for (const char* f : {"sweep.csv", "sweep.md", "sweep.json", "sweep.svg", "sweep_args.json"}) CHECK(fs::exists(a / f));
  for (const char* k : {"i0_p0_drop", "i0_p4_drop", "i1_p0_drop", "i1_p4_drop"})
    CHECK(fs::exists(a / "designs" / (std::string(k) + ".json")));
  CHECK(first.err.find("4 to pack") != std::string::npos);
  const std::string csv_a = slurp(a / "sweep.csv");
  REQUIRE(lines(csv_a).size() == 5);

  // Interrupted sweep: one record missing.
  fs::copy(a, b, fs::copy_options::recursive);
  fs::remove(b / "sweep.csv");
  fs::remove(b / "designs" / "i1_p0_drop.json");
  const auto second = run_packbed(grid + " --out '" + b.string() + "'");
  INFO(second.err);
  REQUIRE(second.code == 0);
  CHECK(second.err.find("1 to pack") != std::string::npos);
  CHECK(second.err.find("3 resumed") != std::string::npos);
  CHECK(fs::exists(b / "designs" / "i1_p0_drop.json"));
  const std::string csv_b = slurp(b / "sweep.csv");
  CHECK(without_timing(csv_b) == without_timing(csv_a));
  // The reused rows are the saved ones, timings included; only the repacked row has a new wall time.
  const std::vector<std::string> la = lines(csv_a), lb = lines(csv_b);
  for (std::size_t k : {1u, 2u, 4u}) CHECK(la[k] == lb[k]);
  CHECK(lb[3].find(",1,0,drop,ok,") != std::string::npos);
  CHECK(second.out.find("rank") == 0);

  // A complete directory: nothing to pack.
  const auto third = run_packbed(grid + " --out '" + b.string() + "'");
  CHECK(third.code == 0);
  CHECK(third.err.find("0 to pack") != std::string::npos);

  // A record saved while the scene echo still had drop.release_height (it had no effect) resumes.
  nlohmann::json record = nlohmann::json::parse(slurp(b / "designs" / "i0_p0_drop.json"));
  REQUIRE_FALSE(record["scene"]["drop"].contains("release_height"));
  record["scene"]["drop"]["release_height"] = 0.0035;
  std::ofstream(b / "designs" / "i0_p0_drop.json") << record.dump(2);
  const auto old_record = run_packbed(grid + " --out '" + b.string() + "'");
  CHECK(old_record.code == 0);
  CHECK(old_record.err.find("0 to pack") != std::string::npos);

  // A directory saved before an option existed (no "friction" key) still resumes while it is unset.
  nlohmann::json saved_args = nlohmann::json::parse(slurp(b / "sweep_args.json"));
  REQUIRE(saved_args.contains("friction"));
  saved_args.erase("friction");
  std::ofstream(b / "sweep_args.json") << saved_args.dump(2);
  const auto older = run_packbed(grid + " --out '" + b.string() + "'");
  CHECK(older.code == 0);
  CHECK(older.err.find("0 to pack") != std::string::npos);
  const auto with_friction = run_packbed(grid + " --friction 0.3 --out '" + b.string() + "'");
  CHECK(with_friction.code == 2);
  CHECK(with_friction.err.find("friction was absent") != std::string::npos);

  // Other arguments in the same directory: refused, naming --out and what differs, nothing changed.
  const auto other = run_packbed("sweep --scene '" + scene + "' --inserts 0..2 --plates 0,4 --out '" + b.string() + "'");
  CHECK(other.code == 2);
  CHECK(other.err.find("--out") != std::string::npos);
  CHECK(other.err.find("inserts") != std::string::npos);
  CHECK(slurp(b / "sweep.csv") == csv_b);

  // A design packed but not analysed is saved as retryable and packed again; a final failure is not.
  for (const bool retryable : {true, false}) {
    nlohmann::json record = nlohmann::json::parse(slurp(b / "designs" / "i0_p4_drop.json"));
    record["status"] = "failed";
    record["error"] = "analysis failed: a test";
    record["retryable"] = retryable;
    std::ofstream(b / "designs" / "i0_p4_drop.json") << record.dump(1);
    const auto retry = run_packbed(grid + " --out '" + b.string() + "'");
    CHECK(retry.code == 0);
    CHECK(retry.err.find(retryable ? "1 to pack" : "0 to pack") != std::string::npos);
  }
}

TEST_CASE("packbed sweep reports designs the geometry cannot hold instead of failing", "[regression]") {
  const fs::path dir = scratch_dir() / "sweep_plates";
  fs::remove_all(dir);
  // 16 plates leave the wedges near the axis empty (warning); 64 plates leave no room at all. No
  // --method: the sweep packs with rigid.
  const auto r = run_packbed("sweep --scene '" + tiny_scene() + "' --inserts 1 --plates 16,64 --out '" +
                             dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<std::string> rows = lines(slurp(dir / "sweep.csv"));
  REQUIRE(rows.size() == 3);
  CHECK(rows[1].find("1,16,rigid,ok,") != std::string::npos);
  CHECK(rows[1].find("admit no particle") != std::string::npos);
  CHECK(rows[2].find("1,64,rigid,failed,") != std::string::npos);
  CHECK(rows[2].find("plates.count") != std::string::npos);
  CHECK(r.out.find("i1_p64_rigid: not packed") != std::string::npos);
  const auto j = nlohmann::json::parse(slurp(dir / "sweep.json"));
  CHECK(j["designs"][1]["status"] == "failed");
  CHECK(j["fidelity"].is_null());
}

TEST_CASE("packbed sweep: a bad grid or a preset without that wall is an input error with no output", "[regression]") {
  const fs::path dir = scratch_dir() / "sweep_bad";
  fs::remove_all(dir);
  const auto r1 = run_packbed("sweep --preset b --inserts 0..2 --plates 0,4 --out '" + dir.string() + "'");
  CHECK(r1.code == 2);
  CHECK(r1.err.find("--plates") != std::string::npos);
  const auto r2 = run_packbed("sweep --preset b --inserts 7..2 --out '" + dir.string() + "'");
  CHECK(r2.code == 2);
  CHECK(r2.err.find("--inserts") != std::string::npos);
  const auto r3 = run_packbed("sweep --preset b --inserts 0..2 --method drop,lbm --out '" + dir.string() + "'");
  CHECK(r3.code == 2);
  CHECK(r3.err.find("--method") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("a sweep record of a run whose analysis failed is retryable and keeps that through JSON", "[unit]") {
  packbed::PackRun run;
  run.method = "drop";
  run.analysis_error = "analysis.window_height: the levelled bed has no height";
  const packbed::SweepRecord r = packbed::sweep_record(run, "i0_p0_drop", "b");
  CHECK_FALSE(r.ok);
  CHECK(r.retryable);
  CHECK(r.error.find("analysis failed") == 0);
  const packbed::SweepRecord back = packbed::sweep_record_from_json(packbed::to_json(r));
  CHECK(back.retryable);
  CHECK_FALSE(back.ok);
  nlohmann::json old = packbed::to_json(r);
  old.erase("retryable");  // saved before the key existed: final
  CHECK_FALSE(packbed::sweep_record_from_json(old).retryable);
}

TEST_CASE("sweep table with seed ensembles: designs within noise of the next are marked", "[unit]") {
  // Three designs of one method: 0.450 ± 0.001, 0.448 ± 0.001 (2 s.e. of the difference: 0.0028, so
  // within noise), 0.440 ± 0.001 (0.008 below: resolved).
  std::vector<SweepRecord> records = {record(0, 0, "rigid", 0.440, 1e-9), record(1, 0, "rigid", 0.448, 1e-9),
                                      record(2, 0, "rigid", 0.450, 1e-9)};
  for (SweepRecord& r : records) {
    r.seeds = 4;
    r.porosity_stderr = 0.001;
  }
  const SweepTable t = make_sweep_table(records);
  CHECK(t.rows[2].rank == 1);
  CHECK(t.rows[2].within_noise_of_next);   // 0.450 vs 0.448
  CHECK_FALSE(t.rows[1].within_noise_of_next);  // 0.448 vs 0.440
  CHECK_FALSE(t.rows[0].within_noise_of_next);  // last: nothing below
  REQUIRE(t.rows[1].porosity_gain_stderr);
  CHECK(*t.rows[1].porosity_gain_stderr == Approx(std::sqrt(2.0) * 0.001));
  CHECK_FALSE(t.rows[0].porosity_gain_stderr);  // the base itself
  std::ostringstream csv;
  write_sweep_csv(csv, t);
  const std::vector<std::string> row = split_csv_line(lines(csv.str())[3]);  // i2, the first design ranked
  REQUIRE(row.size() == 25);
  CHECK(row[21] == "4");
  CHECK(row[24] == "1");
}

TEST_CASE("packbed sweep --repeat ranks by the mean of the seeds' pours", "[regression]") {
  const std::string scene = tiny_scene();
  const fs::path dir = scratch_dir() / "sweep_repeat";
  fs::remove_all(dir);
  const auto r = run_packbed("sweep --scene '" + scene + "' --inserts 0,1 --method drop --repeat 2 --out '" +
                             (dir / "sweep").string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const nlohmann::json sweep = nlohmann::json::parse(slurp(dir / "sweep" / "sweep.json"));
  for (const nlohmann::json& design : sweep.at("designs")) {
    const int inserts = design.at("inserts").get<int>();
    INFO("inserts " << inserts);
    CHECK(design.at("seeds").get<int>() == 2);
    // The same pours run one by one (seeds 5 and 6 of the scene) give the per-seed values and the mean.
    std::vector<double> single;
    for (int seed : {5, 6}) {
      const fs::path out = dir / ("i" + std::to_string(inserts) + "_s" + std::to_string(seed));
      REQUIRE(run_packbed("--method drop --scene '" + scene + "' --inserts " + std::to_string(inserts) + " --seed " +
                          std::to_string(seed) + " --out '" + out.string() + "'").code == 0);
      single.push_back(nlohmann::json::parse(slurp(out / "report.json")).at("porosity").at("bulk").at("mean").get<double>());
    }
    CHECK(design.at("seed_porosities").get<std::vector<double>>() == single);
    CHECK(design.at("porosity_mean").get<double>() == Approx((single[0] + single[1]) / 2).epsilon(1e-12));
    CHECK(design.at("porosity_stderr").get<double>() == Approx(std::abs(single[0] - single[1]) / 2).epsilon(1e-9));
  }
  // Another --repeat is another sweep: the saved one is not resumed with it.
  const auto again = run_packbed("sweep --scene '" + scene + "' --inserts 0,1 --method drop --repeat 3 --out '" +
                                 (dir / "sweep").string() + "'");
  CHECK(again.code == 2);
  CHECK(again.err.find("repeat") != std::string::npos);
}
