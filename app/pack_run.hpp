#pragma once
// One packing run as the command line sees it: the scene through one method, then the porosity
// layer, with the timings. Shared by `packbed --method`, `compare` and `sweep`.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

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

// The packers `--method` accepts: "drop" (fast) and "dem" (reference). A drop bed relaxed by DEM
// was measured and removed: it closed about a quarter of the gap to DEM (README, bench/README.md).
const std::vector<std::string>& packing_methods();

// What `compare --methods` accepts: the packers and "liggghts" (the exported deck, when installed).
const std::vector<std::string>& compare_methods();

// `analysis`: the stages to run (all by default; sweep and calibrate ask only for their tables').
PackRun pack_and_analyse(const Scene& scene, const std::string& method, int threads,
                         const Progress& progress, const AnalysisOptions& analysis = AnalysisOptions{});

// The scene's assumptions or warnings that concern `method`: resolution also settles the DEM time
// step and insertion region, which a drop run never uses (those notes start with "dem").
std::vector<std::string> notes_for_method(const std::vector<std::string>& notes, const std::string& method);

// The analysis' warnings (packing faults, under-filled cells) on stderr, one "packbed: warning: ..." line each.
void print_analysis_warnings(const AnalysisReport& analysis);

// Prints the scene's assumptions and warnings for `method` on stderr, one "packbed: ..." line each.
void print_scene_notes(const Scene& scene, const std::string& method);

nlohmann::json report_json(const PackRun& run);
void print_summary(std::ostream& out, const PackRun& run);

// report.json, profile.csv, rdf.csv and the SVG plots; the caller commits.
void write_analysis_files(OutputDir& out, const PackRun& run);

// Writes particles.csv, particles.dump, particles.vtk, report.json, profile.csv, rdf.csv and the
// SVG plots into dir, all or nothing.
void write_run(const std::string& dir, const PackRun& run);

}  // namespace packbed
