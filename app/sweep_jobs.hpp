#pragma once
// `packbed sweep --emit-jobs DIR` and `--collect DIR`: the sweep's designs as separate jobs for a
// cluster. DIR holds one resolved scene per design (scenes/<design>.toml, the scene echo, so a job
// packs exactly what the sweep would), jobs.txt (one shell command per job, run from DIR, paths
// relative to it, so the folder can be copied anywhere), slurm.sh (a Slurm job array over jobs.txt),
// parallel.sh (GNU parallel over jobs.txt, or a plain loop without it) and sweep_jobs.json, the
// manifest --collect reads. Each job writes runs/<key>/ (report.json among its files); LIGGGHTS jobs
// run the deck exported into decks/<design>/ and analyse its dump into runs/<key>/.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep_record.hpp"
#include "core/scene.hpp"

namespace packbed {

// The marker command of an emitted folder (core/output_dir.hpp).
inline constexpr const char* kSweepJobsCommand = "sweep-jobs";

struct EmittedJob {
  std::string key, design, method;   // "i3_p8_drop", "i3_p8", "drop"
  std::optional<Scene> scene;        // empty: the design cannot be built
  std::optional<SweepRecord> failed; // then why (a row of the collected table)
};

struct JobsRequest {
  std::filesystem::path dir;
  std::string preset;
  nlohmann::json arguments;  // the sweep's arguments (what makes two sweeps the same)
  int threads = 1;           // per job
  int repeat = 1;            // seeds per job (sweep --repeat; the job runs packbed --repeat K)
  bool fit = false;          // --fit was asked for: --collect fits without being told again
};

// The line of jobs.txt for one job (run from DIR; $PACKBED, $LIGGGHTS override the programs). A job
// whose runs/<key>/report.json exists is skipped, so rerunning the scripts runs what is missing.
std::string job_command(const EmittedJob& job, int threads, int repeat = 1);

// Checks DIR (new or empty, under the --emit-jobs key), then writes it all-or-nothing.
void emit_sweep_jobs(const JobsRequest& request, const std::vector<EmittedJob>& jobs);

struct CollectedSweep {
  std::string preset;
  nlohmann::json arguments;
  std::vector<std::string> methods;  // in the order the sweep listed them
  bool fit = false;
  std::vector<SweepRecord> records;  // grid order; finished jobs and designs that cannot be built
  std::vector<std::string> missing;  // keys of the jobs with no usable report
  std::vector<std::string> missing_reasons;  // one per missing key
};

// Reads DIR/sweep_jobs.json and every runs/<key>/report.json. InputError on --collect when DIR is not
// an emitted sweep.
CollectedSweep collect_sweep_jobs(const std::filesystem::path& dir);

}  // namespace packbed
