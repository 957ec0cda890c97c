#pragma once
// One packing run as the command line sees it: the scene through one method, then the porosity
// layer, with the timings. Shared by `packbed --method`, `compare` and `sweep`.
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/output_dir.hpp"
#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"
#include "packers/dem/dem_packer.hpp"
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
  // Empty when the pour placed every sphere and (dem) settled; else what fell short.
  std::string pour_error;
  // Empty when the analysis succeeded; else why it failed (the packing is still kept and written).
  std::string analysis_error;
  // With --repeat: the seed ensemble this run heads (report.json porosity.ensemble), else null.
  nlohmann::json ensemble;
};

// How every command words a pour that fell short (`why` is PackRun::pour_error or report.json's
// pour_incomplete), after its own "warning:"/"error:" and context.
inline std::string pour_incomplete_text(const std::string& why) { return "pour incomplete: " + why; }

// Exit codes of a packing command (README, "Exit codes").
inline constexpr int kExitAnalysisFailed = 3;  // packed and written, but the bed could not be analysed
inline constexpr int kExitPourIncomplete = 4;  // packed, analysed and written, but the pour fell short
inline constexpr int kExitJobsMissing = 5;     // sweep --collect: tables written, some jobs not finished
inline constexpr int kExitInterrupted = 6;     // stopped by SIGINT/SIGTERM with a checkpoint: packbed resume

// A command that cannot finish after packing (e.g. calibrate on a bed it cannot analyse): main prints
// the message and exits with the code.
struct RunFailure : std::runtime_error {
  RunFailure(const std::string& message, int code) : std::runtime_error(message), exit_code(code) {}
  int exit_code;
};

// What a packer hands back to the command line: the packing, its statistics as JSON, and what fell
// short (empty when the pour is complete).
struct MethodOutput {
  Packing packing;
  nlohmann::json report;
  std::string shortfall;
};

// What a run may do besides packing: checkpoints of a dem pour (`packbed resume`); the other
// packers take none.
struct RunControl {
  DemCheckpoints checkpoints;
};

// One packing method: its name, its line in --help, and how to run it.
struct PackingMethod {
  std::string name, help;
  MethodOutput (*pack)(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress,
                       const RunControl& control);
  bool models_friction = false;  // its bed depends on the particle friction (what calibrate varies)
  bool checkpoints = false;      // a run with --out saves checkpoints and can be resumed
  bool reference = false;        // the one compare judges the others against when it ran
};

// The packers, one entry each (app/pack_run.cpp): --method, its help, its errors and the dispatch are
// all built from this list. A drop bed relaxed by DEM was measured and removed: it closed about a
// quarter of the gap to DEM (README, bench/README.md).
const std::vector<PackingMethod>& packing_methods();
std::vector<std::string> packing_method_names();
// The entry of `name`, or nullptr when no packer has that name (liggghts, a typo).
const PackingMethod* find_packing_method(const std::string& name);
// The entry of `name`; InputError on `key` naming the valid ones when there is none.
const PackingMethod& packing_method(const std::string& name, const std::string& key = "--method");
// "drop (fast, the default), dem (reference)": for help texts.
std::string packing_methods_help();

// What `compare --methods` accepts: the packers and "liggghts" (the exported deck, when installed).
const std::vector<std::string>& compare_methods();

// `analysis`: the stages to run (all by default; sweep and calibrate ask only for their tables').
PackRun pack_and_analyse(const Scene& scene, const std::string& method, int threads,
                         const Progress& progress, const AnalysisOptions& analysis = AnalysisOptions{},
                         const RunControl& control = RunControl{});

// The scene's assumptions or warnings that concern `method` (a note names the method it concerns, or
// none when it concerns every run).
std::vector<std::string> notes_for_method(const std::vector<Note>& notes, const std::string& method);

// The analysis' warnings (packing faults, under-filled cells) on stderr, one "packbed: warning: ..." line each.
void print_analysis_warnings(const AnalysisReport& analysis);

// Prints the scene's assumptions and warnings for `method` on stderr, one "packbed: ..." line each.
void print_scene_notes(const Scene& scene, const std::string& method);

nlohmann::json report_json(const PackRun& run);

// The scene plan (expected bed height, free area, cells and the sizes they admit) as JSON, and as
// lines on `out` ("packbed: plan: ...").
nlohmann::json plan_json(const Scene& scene);
void print_plan(std::ostream& out, const Scene& scene);
void print_summary(std::ostream& out, const PackRun& run);

// report.json, profile.csv, rdf.csv, the SVG plots and slice.svg (the cross-sections at mid-bed) under
// `prefix`; the caller commits. Only report.json when the analysis failed (no bed span, no mid-bed).
void write_analysis_files(OutputDir& out, const PackRun& run, const std::string& prefix = "");

// particles.csv, particles.dump, particles.vtk and the analysis files (report.json only, saying what
// failed, when the analysis failed), under `prefix` ("" or "drop/"); the caller commits.
void write_run_files(OutputDir& out, const std::string& prefix, const PackRun& run);

// The exit code of a finished run: 0, kExitAnalysisFailed or kExitPourIncomplete; prints the errors.
int report_run_errors(const PackRun& run);
// The same over several runs (methods, seeds), each run's errors printed: a failed analysis
// outranks a pour that fell short.
int report_run_errors(const std::vector<PackRun>& runs);

}  // namespace packbed
