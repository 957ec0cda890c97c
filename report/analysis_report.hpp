#pragma once
// The analysis report as files: the report.json objects and the profile and g(r) tables and plots.
// The porosity layer returns plain data (porosity/analysis.hpp); this is how it is written.
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "porosity/analysis.hpp"
#include "porosity/seed_ensemble.hpp"

namespace packbed {

// The "porosity", "structure", "correlations" and "permeability" objects of report.json.
nlohmann::json to_json(const AnalysisReport& report);

// report.json's porosity.ensemble: mean, std, stderr, k, the seeds and per-seed values, and the
// same per cell.
nlohmann::json to_json(const SeedEnsemble& ensemble);

void write_profile_csv(std::ostream& out, const AnalysisReport& report);  // distance_m,porosity
void write_rdf_csv(std::ostream& out, const AnalysisReport& report);      // r_m,g
void write_shell_profile_csv(std::ostream& out, const AnalysisReport& report);  // distance_m,porosity
// distance_m,window_1,...,window_n (surface method per control window)
void write_window_profiles_csv(std::ostream& out, const AnalysisReport& report);
std::string profile_svg(const AnalysisReport& report);
std::string rdf_svg(const AnalysisReport& report);

}  // namespace packbed
