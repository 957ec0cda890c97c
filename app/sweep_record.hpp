#pragma once
// One finished job of a sweep (one design packed by one method), as saved in DIR/designs/<key>.json
// the moment it completes, so an interrupted sweep resumes where it stopped. The table is always built
// from these records, freshly computed or reloaded, so both give the same figures.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace packbed {

struct PackRun;

struct SweepCell {
  std::string name;
  double porosity = 0.0;
  bool accessible = true;
};

struct SweepRecord {
  std::string key, preset, method;
  bool ok = true;                     // false: the design could not be packed (error says why)
  std::string error;
  bool retryable = false;             // failed after packing (the analysis): a resumed sweep packs it again
  std::vector<std::string> warnings;  // the scene's (e.g. cells no particle fits into)
  int inserts = 0, plates = 0;
  std::int64_t particles = 0;
  double D_over_d = 0.0;              // container diameter over mean particle diameter
  // Free-area weighted mean of the accessible cells' D'/d (for concentric inserts alone every cell has
  // the same gap, D' = D/(2n+1) - t); the correlations are evaluated at it.
  double dprime_over_d = 0.0;
  // One pour: the bulk porosity and the spread of its control windows. With --repeat K: the mean
  // over the seeds' bulk porosities and their spread, with the mean's standard error.
  double porosity_mean = 0.0, porosity_std = 0.0;
  int seeds = 1;                       // pours averaged (1 without --repeat)
  double porosity_stderr = 0.0;        // standard error of porosity_mean over seeds (0 for one pour)
  std::vector<double> seed_porosities; // bulk porosity per seed, seed order (empty for one pour)
  std::vector<std::uint64_t> excluded_seeds;  // pours whose analysis failed
  double jeschar = 0.0, sonntag = 0.0, de_klerk = 0.0;
  // The structure analysis' order detection (q6 bond order): empty when it did not run (records saved
  // before the sweep analysed structure).
  std::optional<bool> ordered;
  double crystal_fraction = 0.0;
  double permeability = 0.0;          // Kozeny–Carman with Mehta–Hawley, free-area mean over cells [m^2]
  double flow_gain_de_klerk = 0.0;    // the analysis' gain against the De Klerk porosity of the bare container
  double pack_s = 0.0, analyse_s = 0.0;
  std::vector<SweepCell> cells;
  nlohmann::json scene;               // resolved scene echo: a resumed sweep must match it
};

SweepRecord sweep_record(const PackRun& run, const std::string& key, const std::string& preset);

// Several seeds of one design (sweep --repeat): the record of the first analysed pour, its porosity
// and cells replaced by the seed ensemble's (porosity.ensemble of report.json, app/seed_runs.hpp);
// permeability, structure and timings stay that pour's (times summed over the pours).
SweepRecord sweep_record(const std::vector<PackRun>& runs, const std::string& key, const std::string& preset);

// Puts an ensemble (report.json porosity.ensemble) into a record: porosity_mean/std/stderr, seeds,
// seed_porosities, excluded_seeds and the cells' porosities.
void apply_ensemble(SweepRecord& record, const nlohmann::json& ensemble);

// The same record from a run's report.json (what `packbed --out` or `packbed analyse --out` wrote), for
// a sweep run as separate jobs. `method` is the job's (an analysed LIGGGHTS dump reports "input").
// Throws nlohmann::json::exception when the report lacks a key the record needs.
SweepRecord sweep_record_from_report(const nlohmann::json& report, const std::string& key, const std::string& preset,
                                     const std::string& method);

nlohmann::json to_json(const SweepRecord& record);
SweepRecord sweep_record_from_json(const nlohmann::json& j);

// A saved record, report or manifest; nullopt when the file is missing, torn or not JSON (a run
// killed while writing): the caller treats it as not there.
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p);

}  // namespace packbed
