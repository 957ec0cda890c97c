#include "app/sweep_record.hpp"

#include <cmath>

#include "app/pack_run.hpp"
#include "core/scene_echo.hpp"
#include "porosity/correlations.hpp"

namespace packbed {
namespace {

// JSON has no NaN (a one-window bed has no spread): stored as null, read back as NaN.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  return v.is_null() ? std::nan("") : v.get<double>();
}

}  // namespace

SweepRecord sweep_record(const PackRun& run, const std::string& key, const std::string& preset) {
  SweepRecord r;
  r.key = key;
  r.preset = preset;
  r.method = run.method;
  r.warnings = notes_for_method(run.scene.warnings, run.method);
  r.warnings.insert(r.warnings.end(), run.analysis.warnings.begin(), run.analysis.warnings.end());
  if (!run.pour_error.empty()) r.warnings.push_back("pour incomplete: " + run.pour_error);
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
  double area = 0, weighted = 0;
  for (const CellPorosity& c : a.cells) {
    r.cells.push_back({c.cell.name, c.porosity, c.accessible});
    if (!c.accessible) continue;
    area += c.cell.area;
    weighted += c.cell.area * c.gap_over_d;
  }
  r.dprime_over_d = area > 0 ? weighted / area : a.D_over_d;
  r.porosity_mean = a.bulk_mean;
  r.porosity_std = a.bulk_std;
  r.jeschar = porosity::jeschar_porosity(r.dprime_over_d);
  r.sonntag = porosity::sonntag_porosity(r.dprime_over_d);
  r.de_klerk = porosity::de_klerk_porosity(r.dprime_over_d);
  r.permeability = a.permeability;
  r.flow_gain_de_klerk = a.flow_gain;
  r.pack_s = run.pack_s;
  r.analyse_s = run.analyse_s;
  r.scene = to_json(run.scene);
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
          {"jeschar", number(r.jeschar)},
          {"sonntag", number(r.sonntag)},
          {"de_klerk", number(r.de_klerk)},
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
  r.jeschar = number(j, "jeschar");
  r.sonntag = number(j, "sonntag");
  r.de_klerk = number(j, "de_klerk");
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

}  // namespace packbed
