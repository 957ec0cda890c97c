// `packbed analyse` tells the truth about its input: spheres outside the container or in each other
// are counted and named in warnings, --strict makes them an error, and no porosity leaves [0, 1].
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/packing_io.hpp"
#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::Packing;
using packbed::testing::run_packbed;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string& small_scene = packbed::testing::small_b_scene;

// small_b packed by drop, read back.
Packing packed_bed() {
  const fs::path dir = scratch_dir() / "truth_bed";
  fs::remove_all(dir);
  const auto r = run_packbed("--method drop --scene '" + small_scene + "' --out '" + dir.string() + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  return packbed::read_packing((dir / "particles.csv").string());
}

fs::path written(const Packing& p, const std::string& name) {
  const fs::path file = scratch_dir() / name;
  std::ofstream out(file);
  packbed::write_particles_csv(out, p);
  return file;
}

packbed::testing::BinaryRun analyse(const fs::path& file, const fs::path& out, const std::string& extra = "") {
  fs::remove_all(out);
  return run_packbed("analyse '" + file.string() + "' --scene '" + small_scene + "' --out '" + out.string() + "' " + extra);
}

// Every porosity in the report is null or within [0, 1].
void check_porosities_in_range(const nlohmann::json& porosity) {
  for (const auto& w : porosity["windows"])
    if (!w["porosity"].is_null()) {
      CHECK(w["porosity"].get<double>() >= 0.0);
      CHECK(w["porosity"].get<double>() <= 1.0);
    }
  for (const auto& c : porosity["cells"])
    if (!c["porosity"].is_null()) {
      CHECK(c["porosity"].get<double>() >= 0.0);
      CHECK(c["porosity"].get<double>() <= 1.0);
    }
}

}  // namespace

TEST_CASE("analyse: spheres outside the container are counted and named; --strict refuses them", "[regression]") {
  Packing p = packed_bed();
  std::int64_t moved = 0;
  for (Eigen::Index i = 0; i < p.radii.size(); i += 10, ++moved) p.centres(0, i) += 0.5;  // 0.5 m off
  const fs::path file = written(p, "outside.csv"), out = scratch_dir() / "outside_out";
  const auto r = analyse(file, out);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("outside the container") != std::string::npos);
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  CHECK(report["porosity"]["faults"]["outside_container"].get<std::int64_t>() == moved);
  bool named = false;
  for (const auto& w : report["warnings"]) named = named || w.get<std::string>().find("outside the container") != std::string::npos;
  CHECK(named);
  check_porosities_in_range(report["porosity"]);

  const auto strict = analyse(file, out, "--strict");
  CHECK(strict.code == 2);
  CHECK(strict.err.find("--strict") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("analyse: a packing whose spheres share space never yields a porosity outside [0, 1]", "[regression]") {
  const Packing bed = packed_bed();
  // Every sphere three times: the exact method would count the solid three times (porosity < 0).
  Packing tripled;
  const Eigen::Index n = bed.radii.size();
  tripled.centres.resize(3, 3 * n);
  tripled.radii.resize(3 * n);
  for (int k = 0; k < 3; ++k) {
    tripled.centres.middleCols(k * n, n) = bed.centres;
    tripled.radii.segment(k * n, n) = bed.radii;
  }
  const fs::path out = scratch_dir() / "tripled_out";
  const auto r = analyse(written(tripled, "tripled.csv"), out);
  CHECK(r.code == 2);
  CHECK(r.err.find("packing") != std::string::npos);
  CHECK(r.err.find("porosity_method") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  // Every tenth sphere doubled, shifted by a third of its radius: the bulk stays a porosity, the pairs
  // are counted and named.
  Packing doubled = bed;
  std::vector<Eigen::Index> src;
  for (Eigen::Index i = 0; i < n; i += 10) src.push_back(i);
  const Eigen::Index m = static_cast<Eigen::Index>(src.size());
  doubled.centres.conservativeResize(3, n + m);
  doubled.radii.conservativeResize(n + m);
  for (Eigen::Index k = 0; k < m; ++k) {
    doubled.centres.col(n + k) = bed.centres.col(src[static_cast<std::size_t>(k)]);
    doubled.centres(2, n + k) += bed.radii[src[static_cast<std::size_t>(k)]] / 3;
    doubled.radii[n + k] = bed.radii[src[static_cast<std::size_t>(k)]];
  }
  const fs::path out2 = scratch_dir() / "doubled_out";
  const auto r2 = analyse(written(doubled, "doubled.csv"), out2);
  INFO(r2.err);
  REQUIRE(r2.code == 0);
  CHECK(r2.err.find("pairs of spheres overlap") != std::string::npos);
  const auto report = nlohmann::json::parse(slurp(out2 / "report.json"));
  CHECK(report["porosity"]["faults"]["overlapping_pairs"].get<std::int64_t>() >= m);
  CHECK(report["porosity"]["faults"]["max_overlap_relative"].get<double>() > 0.6);
  check_porosities_in_range(report["porosity"]);
}

TEST_CASE("analyse: a packer's bed has no faults", "[regression]") {
  const fs::path out = scratch_dir() / "clean_out";
  const auto r = analyse(written(packed_bed(), "clean.csv"), out, "--strict");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  const auto& f = report["porosity"]["faults"];
  CHECK(f["outside_container"] == 0);
  CHECK(f["in_walls"] == 0);
  CHECK(f["overlapping_pairs"] == 0);
}
