#include "app/sweep_record.hpp"

#include <cmath>
#include <fstream>

#include "app/pack_run.hpp"
#include "app/seed_runs.hpp"
#include "core/scene_echo.hpp"
#include "porosity/cell_gap.hpp"
#include "porosity/correlations.hpp"

namespace packbed {
namespace {

// JSON has no NaN (a one-window bed has no spread): stored as null, read back as NaN.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  return v.is_null() ? std::nan("") : v.get<double>();
}

// D'/d of the design from its cells, and the correlations at it: one rule for records made from a
// run and from a report.
void set_gap_and_correlations(SweepRecord& r, const std::vector<porosity::CellGap>& gaps) {
  r.dprime_over_d = porosity::design_gap_over_d(gaps, r.D_over_d);
  r.jeschar = porosity::jeschar_porosity(r.dprime_over_d);
  r.sonntag = porosity::sonntag_porosity(r.dprime_over_d);
  r.de_klerk = porosity::de_klerk_porosity(r.dprime_over_d);
}

}  // namespace

SweepRecord sweep_record(const PackRun& run, const std::string& key, const std::string& preset) {
  SweepRecord r;
  r.key = key;
  r.preset = preset;
  r.method = run.method;
  r.warnings = notes_for_method(run.scene.warnings, run.method);
  r.warnings.insert(r.warnings.end(), run.analysis.warnings.begin(), run.analysis.warnings.end());
  if (!run.pour_error.empty()) r.warnings.push_back(pour_incomplete_text(run.pour_error));
  r.inserts = run.scene.inserts.count;
  r.plates = run.scene.plates.count;
  r.particles = static_cast<std::int64_t>(run.packing.size());
  r.pack_s = run.pack_s;
  r.scene = to_json(run.scene);
  if (!run.analysis_error.empty()) {  // packed but not analysed: a rerun may pack it differently
    r.ok = false;
    r.retryable = true;
    r.error = "analysis failed: " + run.analysis_error;
    return r;
  }
  const AnalysisReport& a = run.analysis;
  r.D_over_d = a.D_over_d;
  std::vector<porosity::CellGap> gaps;
  for (const CellPorosity& c : a.cells) {
    r.cells.push_back({c.cell.name, c.porosity, c.accessible});
    gaps.push_back({c.cell.area, c.gap_over_d, c.accessible});
  }
  set_gap_and_correlations(r, gaps);
  r.porosity_mean = a.bulk_mean;
  r.porosity_std = a.bulk_std;
  if (a.structure) {
    r.ordered = a.structure->ordered;
    r.crystal_fraction = a.structure->crystal_fraction;
  }
  r.permeability = a.permeability;
  r.flow_gain_de_klerk = a.flow_gain;
  r.analyse_s = run.analyse_s;
  return r;
}

void apply_ensemble(SweepRecord& r, const nlohmann::json& ensemble) {
  r.seeds = ensemble.at("k").get<int>();
  r.porosity_mean = ensemble.at("mean").get<double>();
  r.porosity_std = ensemble.at("std").get<double>();
  r.porosity_stderr = ensemble.at("stderr").get<double>();
  r.seed_porosities = ensemble.at("values").get<std::vector<double>>();
  if (ensemble.contains("excluded_seeds")) r.excluded_seeds = ensemble.at("excluded_seeds").get<std::vector<std::uint64_t>>();
  for (const nlohmann::json& c : ensemble.at("cells"))
    for (SweepCell& cell : r.cells)
      if (cell.name == c.at("name").get<std::string>()) cell.porosity = c.at("mean").get<double>();
}

SweepRecord sweep_record(const std::vector<PackRun>& runs, const std::string& key, const std::string& preset) {
  std::size_t base = 0;
  while (base + 1 < runs.size() && !runs[base].analysis_error.empty()) ++base;
  SweepRecord r = sweep_record(runs.at(base), key, preset);
  if (!r.ok) return r;  // no pour could be analysed: retried as one
  r.pack_s = r.analyse_s = 0.0;
  for (const PackRun& run : runs) {
    r.pack_s += run.pack_s;
    r.analyse_s += run.analyse_s;
  }
  apply_ensemble(r, ensemble_json(runs));
  return r;
}

SweepRecord sweep_record_from_report(const nlohmann::json& report, const std::string& key, const std::string& preset,
                                     const std::string& method) {
  SweepRecord r;
  r.key = key;
  r.preset = preset;
  r.method = method;
  r.warnings = report.at("warnings").get<std::vector<std::string>>();
  if (report.contains("pour_incomplete"))
    r.warnings.push_back(pour_incomplete_text(report.at("pour_incomplete").get<std::string>()));
  r.scene = report.at("scene");
  r.inserts = r.scene.at("inserts").at("count").get<int>();
  r.plates = r.scene.at("plates").at("count").get<int>();
  r.particles = report.at("particles").get<std::int64_t>();
  r.pack_s = report.at("timing").at("pack_s").get<double>();
  r.analyse_s = report.at("timing").at("analyse_s").get<double>();
  if (report.contains("analysis_failed")) {  // as sweep_record: a rerun may pack it differently
    r.ok = false;
    r.retryable = true;
    r.error = "analysis failed: " + report.at("analysis_failed").get<std::string>();
    return r;
  }
  const nlohmann::json& porosity = report.at("porosity");
  r.D_over_d = report.at("correlations").at("D_over_d").get<double>();
  std::vector<porosity::CellGap> gaps;
  for (const nlohmann::json& c : porosity.at("cells")) {
    r.cells.push_back({c.at("name").get<std::string>(), number(c, "porosity"), c.at("accessible").get<bool>()});
    gaps.push_back({c.at("area").get<double>(), c.at("gap_over_d").get<double>(), c.at("accessible").get<bool>()});
  }
  set_gap_and_correlations(r, gaps);
  r.porosity_mean = number(porosity.at("bulk"), "mean");
  r.porosity_std = number(porosity.at("bulk"), "std");
  if (report.contains("structure")) {
    r.ordered = report.at("structure").at("ordered").get<bool>();
    r.crystal_fraction = report.at("structure").at("crystal_fraction").get<double>();
  }
  const nlohmann::json& k = report.at("permeability");
  r.permeability = k.at("bed").get<double>();
  // The sweep gives no reference porosity, so its gain is the one against De Klerk's.
  r.flow_gain_de_klerk = k.at(k.contains("flow_gain_vs_de_klerk_reference") ? "flow_gain_vs_de_klerk_reference" : "flow_gain").get<double>();
  if (porosity.contains("ensemble")) apply_ensemble(r, porosity.at("ensemble"));  // a job run with --repeat
  return r;
}

nlohmann::json to_json(const SweepRecord& r) {
  nlohmann::json cells = nlohmann::json::array();
  for (const SweepCell& c : r.cells) cells.push_back({{"name", c.name}, {"porosity", number(c.porosity)}, {"accessible", c.accessible}});
  return {{"key", r.key},
          {"preset", r.preset},
          {"method", r.method},
          {"status", r.ok ? "ok" : "failed"},
          {"retryable", r.retryable},
          {"error", r.error},
          {"warnings", r.warnings},
          {"inserts", r.inserts},
          {"plates", r.plates},
          {"particles", r.particles},
          {"D_over_d", number(r.D_over_d)},
          {"dprime_over_d", number(r.dprime_over_d)},
          {"porosity_mean", number(r.porosity_mean)},
          {"porosity_std", number(r.porosity_std)},
          {"seeds", r.seeds},
          {"porosity_stderr", number(r.porosity_stderr)},
          {"seed_porosities", r.seed_porosities},
          {"excluded_seeds", r.excluded_seeds},
          {"jeschar", number(r.jeschar)},
          {"sonntag", number(r.sonntag)},
          {"de_klerk", number(r.de_klerk)},
          {"ordered", r.ordered ? nlohmann::json(*r.ordered) : nlohmann::json(nullptr)},
          {"crystal_fraction", number(r.crystal_fraction)},
          {"permeability", number(r.permeability)},
          {"flow_gain_de_klerk", number(r.flow_gain_de_klerk)},
          {"pack_s", number(r.pack_s)},
          {"analyse_s", number(r.analyse_s)},
          {"cells", cells},
          {"scene", r.scene}};
}

SweepRecord sweep_record_from_json(const nlohmann::json& j) {
  SweepRecord r;
  r.key = j.at("key").get<std::string>();
  r.preset = j.at("preset").get<std::string>();
  r.method = j.at("method").get<std::string>();
  r.ok = j.at("status").get<std::string>() == "ok";
  r.error = j.at("error").get<std::string>();
  r.retryable = j.value("retryable", false);  // records saved before the key existed are final
  r.warnings = j.at("warnings").get<std::vector<std::string>>();
  r.inserts = j.at("inserts").get<int>();
  r.plates = j.at("plates").get<int>();
  r.particles = j.at("particles").get<std::int64_t>();
  r.D_over_d = number(j, "D_over_d");
  r.dprime_over_d = number(j, "dprime_over_d");
  r.porosity_mean = number(j, "porosity_mean");
  r.porosity_std = number(j, "porosity_std");
  r.seeds = j.value("seeds", 1);  // records saved before --repeat are one pour each
  r.porosity_stderr = j.contains("porosity_stderr") ? number(j, "porosity_stderr") : 0.0;
  r.seed_porosities = j.value("seed_porosities", std::vector<double>{});
  r.excluded_seeds = j.value("excluded_seeds", std::vector<std::uint64_t>{});
  r.jeschar = number(j, "jeschar");
  r.sonntag = number(j, "sonntag");
  r.de_klerk = number(j, "de_klerk");
  if (j.contains("ordered") && !j.at("ordered").is_null()) r.ordered = j.at("ordered").get<bool>();
  r.crystal_fraction = j.contains("crystal_fraction") ? number(j, "crystal_fraction") : 0.0;
  r.permeability = number(j, "permeability");
  r.flow_gain_de_klerk = number(j, "flow_gain_de_klerk");
  r.pack_s = number(j, "pack_s");
  r.analyse_s = number(j, "analyse_s");
  for (const nlohmann::json& c : j.at("cells"))
    r.cells.push_back({c.at("name").get<std::string>(), number(c, "porosity"), c.at("accessible").get<bool>()});
  r.scene = j.at("scene");
  // Records saved while the echo still had drop.release_height (it never changed a packing) resume.
  if (r.scene.is_object() && r.scene.contains("drop")) r.scene["drop"].erase("release_height");
  return r;
}

std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace packbed
