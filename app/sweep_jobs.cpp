#include "app/sweep_jobs.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "app/scene_options.hpp"
#include "core/input_error.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"
#include "core/size_distribution.hpp"
#include "packers/dem/liggghts_deck.hpp"

namespace packbed {
namespace {

namespace fs = std::filesystem;

constexpr const char* kManifest = "sweep_jobs.json";

std::string scene_file(const std::string& design) { return "scenes/" + design + ".toml"; }
std::string run_dir(const std::string& key) { return "runs/" + key; }
std::string deck_dir(const std::string& design) { return "decks/" + design; }

// The reason of an InputError raised on another key, for one raised on ours.
std::string reason_of(const InputError& e) {
  const std::string what = e.what(), prefix = e.key() + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

std::string slurm_script(std::size_t jobs, int threads) {
  std::ostringstream s;
  s << "#!/bin/sh\n"
       "# packbed sweep as a Slurm job array: task i runs line i+1 of jobs.txt. Submit from this folder:\n"
       "#   cd <this folder> && sbatch slurm.sh\n"
       "# then, when every task has finished: packbed sweep --collect <this folder>\n"
       "# PACKBED (and LIGGGHTS) name the programs when they are not on PATH. Large arrays may exceed the\n"
       "# cluster's MaxArraySize: submit slices with sbatch --array=0-999 slurm.sh, --array=1000-1999 ...\n"
       "#SBATCH --job-name=packbed-sweep\n"
       "#SBATCH --array=0-" << jobs - 1 << "\n"
       "#SBATCH --cpus-per-task=" << threads << "\n"
       "#SBATCH --output=logs/%A_%a.log\n"
       "set -eu\n"
       "cd \"${SLURM_SUBMIT_DIR:-.}\"\n"
       "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" jobs.txt)\n"
       "exec sh -c \"$line\"\n";
  return s.str();
}

std::string parallel_script() {
  return "#!/bin/sh\n"
         "# Every job of jobs.txt on this machine: with GNU parallel when it is installed (JOBS at once,\n"
         "# default one per core), else one after the other. Finished jobs are skipped, so a rerun runs\n"
         "# what is missing. Then: packbed sweep --collect <this folder>\n"
         "cd \"$(dirname \"$0\")\" || exit 1\n"
         "if command -v parallel >/dev/null 2>&1; then\n"
         "  exec parallel --jobs \"${JOBS:-100%}\" < jobs.txt\n"
         "fi\n"
         "status=0\n"
         "while IFS= read -r line; do\n"
         "  sh -c \"$line\" < /dev/null || status=1\n"
         "done < jobs.txt\n"
         "exit $status\n";
}

nlohmann::json manifest_job(const EmittedJob& job) {
  return {{"key", job.key},
          {"design", job.design},
          {"method", job.method},
          {"scene", scene_file(job.design)},
          {"out", run_dir(job.key)}};
}

// The scene echo without what resolution concluded in words: an echoed scene resolves with other
// notes (its radii are given, not assumed) but to the same values.
nlohmann::json scene_values(nlohmann::json scene) {
  scene.erase("assumptions");
  scene.erase("warnings");
  return scene;
}

// One finished job, or why it does not count yet.
std::optional<SweepRecord> collect_job(const fs::path& dir, const nlohmann::json& job, const std::string& preset,
                                       std::string& why_missing) {
  const std::string key = job.at("key").get<std::string>(), out = job.at("out").get<std::string>();
  const std::optional<nlohmann::json> report = read_json_file(dir / out / "report.json");
  if (!report) {
    why_missing = fs::exists(dir / out / "report.json") ? out + "/report.json is unreadable" : out + "/report.json not found";
    return std::nullopt;
  }
  SceneOptions options;
  options.scene_file = (dir / job.at("scene").get<std::string>()).string();
  const Scene scene = load_scene(options);
  if (!report->contains("scene") || scene_values(report->at("scene")) != scene_values(to_json(scene))) {
    why_missing = out + "/report.json is of another scene than " + job.at("scene").get<std::string>();
    return std::nullopt;
  }
  try {
    return sweep_record_from_report(*report, key, preset, job.at("method").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    why_missing = out + "/report.json lacks what the table needs (" + e.what() + ")";
    return std::nullopt;
  }
}

}  // namespace

std::string job_command(const EmittedJob& job, int threads, int repeat) {
  const std::string t = std::to_string(threads), out = run_dir(job.key), scene = scene_file(job.design);
  std::string run;
  if (job.method == "liggghts")
    run = "(cd " + deck_dir(job.design) + " && mpirun -np " + t + " \"${LIGGGHTS:-liggghts}\" -in in.packbed) && " +
          "\"${PACKBED:-packbed}\" analyse " + deck_dir(job.design) + "/packing.dump --scene " + scene + " --out " + out;
  else
    run = "\"${PACKBED:-packbed}\" --scene " + scene + " --method " + job.method + " --threads " + t +
          (repeat > 1 ? " --repeat " + std::to_string(repeat) : "") + " --out " + out;
  return "[ -f " + out + "/report.json ] || " + run;
}

void emit_sweep_jobs(const JobsRequest& q, const std::vector<EmittedJob>& jobs) {
  const std::string dir = q.dir.string();
  std::error_code ec;
  if (fs::exists(q.dir, ec) && !(fs::is_directory(q.dir, ec) && fs::is_empty(q.dir, ec)))
    throw InputError("--emit-jobs", dir + " exists and is not empty: emit into a new folder (emitting again over "
                                          "finished runs would discard them)");
  try {
    check_output_dir(dir, kSweepJobsCommand);
  } catch (const InputError& e) {
    throw InputError("--emit-jobs", reason_of(e));
  }
  OutputDir out(dir, kSweepJobsCommand);
  nlohmann::json listed = nlohmann::json::array(), not_buildable = nlohmann::json::array();
  std::set<std::string> scenes;
  std::string lines;
  std::vector<std::string> keys;  // grid order, every design: the order of the collected table
  for (const EmittedJob& job : jobs) {
    keys.push_back(job.key);
    if (!job.scene) {
      not_buildable.push_back(to_json(*job.failed));
      continue;
    }
    if (scenes.insert(job.design).second) out.file(scene_file(job.design)) << to_toml(*job.scene);
    if (job.method == "liggghts") {
      const fs::path deck = fs::path(out.directory("decks")) / job.design;
      fs::create_directories(deck);
      write_liggghts_deck(*job.scene, draw_radii(*job.scene), deck.string());
    }
    listed.push_back(manifest_job(job));
    lines += job_command(job, q.threads, q.repeat) + "\n";
  }
  if (listed.empty()) throw InputError("--emit-jobs", "no design of the grid can be built: nothing to emit");
  out.directory("runs");
  out.directory("logs");
  out.file("jobs.txt") << lines;
  out.file("slurm.sh") << slurm_script(listed.size(), q.threads);
  out.file("parallel.sh") << parallel_script();
  const nlohmann::json manifest = {{"packbed_version", PACKBED_VERSION}, {"preset", q.preset},
                                   {"arguments", q.arguments},           {"threads", q.threads},
                                   {"fit", q.fit},                       {"keys", keys},
                                   {"jobs", listed},
                                   {"not_buildable", not_buildable}};
  out.file(kManifest) << manifest.dump(2) << "\n";
  out.commit();
  for (const char* script : {"slurm.sh", "parallel.sh"})
    fs::permissions(q.dir / script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
}

CollectedSweep collect_sweep_jobs(const fs::path& dir) {
  const std::optional<nlohmann::json> manifest = read_json_file(dir / kManifest);
  if (!manifest || !manifest->is_object() || !manifest->contains("jobs"))
    throw InputError("--collect", dir.string() + " is not a folder written by --emit-jobs (no readable " +
                                      std::string(kManifest) + ")");
  CollectedSweep c;
  try {
    c.preset = manifest->at("preset").get<std::string>();
    c.arguments = manifest->at("arguments");
    c.methods = c.arguments.at("methods").get<std::vector<std::string>>();
    c.fit = manifest->value("fit", false);
    std::vector<std::pair<std::string, SweepRecord>> keyed;
    for (const nlohmann::json& r : manifest->at("not_buildable")) {
      SweepRecord record = sweep_record_from_json(r);
      keyed.emplace_back(record.key, record);
    }
    for (const nlohmann::json& job : manifest->at("jobs")) {
      std::string why;
      if (std::optional<SweepRecord> r = collect_job(dir, job, c.preset, why)) {
        keyed.emplace_back(r->key, *r);
      } else {
        c.missing.push_back(job.at("key").get<std::string>());
        c.missing_reasons.push_back(why);
      }
    }
    for (const std::string& key : manifest->at("keys").get<std::vector<std::string>>())  // grid order
      for (const auto& [k, record] : keyed)
        if (k == key) c.records.push_back(record);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--collect", dir.string() + "/" + kManifest + " is incomplete: " + e.what());
  }
  return c;
}

}  // namespace packbed
