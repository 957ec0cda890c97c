#pragma once
// One packing run as the command line sees it: the scene through one method, then the porosity
// layer, with the timings. Shared by `packbed --method`, `compare` and `sweep`.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "core/output_dir.hpp"
#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"
#include "porosity/analysis.hpp"

namespace packbed {

struct PackRun {
  Scene scene;
  std::string method;
  int threads = 1;
  Packing packing;
  nlohmann::json method_report;  // the packer's own statistics ("dem" or "drop" object)
  AnalysisReport analysis;
  double pack_s = 0.0;
  double analyse_s = 0.0;
};

PackRun pack_and_analyse(const Scene& scene, const std::string& method, int threads,
                         const Progress& progress);

nlohmann::json report_json(const PackRun& run);
void print_summary(std::ostream& out, const PackRun& run);

// report.json, profile.csv, rdf.csv and the SVG plots; the caller commits.
void write_analysis_files(OutputDir& out, const PackRun& run);

// Writes particles.csv, particles.dump, particles.vtk, report.json, profile.csv, rdf.csv and the
// SVG plots into dir, all or nothing.
void write_run(const std::string& dir, const PackRun& run);

}  // namespace packbed
