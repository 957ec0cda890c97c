// `packbed sweep`: every design of an insert x plate grid, packed by one or two methods, spread over
// the cores; a ranked table, CSV, JSON and a plot. Resumable: each finished job is saved at once in
// DIR/designs/<key>.json and a rerun with the same arguments only packs what is missing.
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/sweep_grid.hpp"
#include "app/sweep_record.hpp"
#include "app/sweep_table.hpp"
#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  SceneOptions scene;  // inserts and plates stay empty: they come from the grid
  // Screening packs with rigid unless told otherwise: dem's numbers in a fraction of its time.
  std::string inserts, plates, methods = "rigid", out;
  int threads = 0;
};

// What makes two sweeps the same: everything that changes a result (not the number of workers). The
// overrides come from the options registered as such, so a new override is compared without a change
// here.
nlohmann::json arguments_json(const SweepOptions& o, const CLI::App& sweep, const std::vector<std::optional<int>>& inserts,
                              const std::vector<std::optional<int>>& plates, const std::vector<std::string>& methods) {
  auto counts = [](const std::vector<std::optional<int>>& v) {
    nlohmann::json j = nlohmann::json::array();
    for (const std::optional<int>& c : v) j.push_back(c ? nlohmann::json(*c) : nlohmann::json("scene"));
    return j;
  };
  const SceneOptions& s = o.scene;
  nlohmann::json args = {
      {"scene", s.scene_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(fs::absolute(s.scene_file).string())},
      {"preset", s.preset.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.preset)},
      {"inserts", counts(inserts)},
      {"plates", counts(plates)},
      {"methods", methods}};
  args.update(overrides_json(sweep));
  return args;
}

// A key missing from the saved side equals null: sweeps saved before an option existed still resume.
std::string first_difference(const nlohmann::json& saved, const nlohmann::json& now) {
  for (auto it = now.begin(); it != now.end(); ++it)
    if (saved.contains(it.key()) ? saved.at(it.key()) != it.value() : !it.value().is_null())
      return it.key() + " was " + (saved.contains(it.key()) ? saved.at(it.key()).dump() : std::string("absent")) +
             ", now " + it.value().dump();
  for (auto it = saved.begin(); it != saved.end(); ++it)
    if (!now.contains(it.key())) return it.key() + " was " + it.value().dump() + ", now absent";
  return "";
}

std::optional<nlohmann::json> read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a torn or foreign file: treat as missing
  }
}

void save_record(const fs::path& designs, const SweepRecord& r) {
  write_file_atomically(designs / (r.key + ".json"), to_json(r).dump(1) + "\n");
}

struct Job {
  SweepJob spec;
  std::string key;
  std::optional<Scene> scene;           // empty when the design cannot be built
  std::optional<SweepRecord> record;    // filled when done (or failed for good)
  bool transient_failure = false;       // failed for a reason a rerun may not repeat: not saved
};

SweepRecord failed_record(const Job& job, const std::string& preset, const std::string& error) {
  SweepRecord r;
  r.key = job.key;
  r.preset = preset;
  r.method = job.spec.method;
  r.ok = false;
  r.error = error;
  r.inserts = job.spec.inserts.value_or(job.scene ? job.scene->inserts.count : 0);
  r.plates = job.spec.plates.value_or(job.scene ? job.scene->plates.count : 0);
  if (job.scene) {
    r.warnings = notes_for_method(job.scene->warnings, job.spec.method);
    r.scene = to_json(*job.scene);
  }
  return r;
}

void run_sweep(const SweepOptions& o, const CLI::App& sweep) {
  std::vector<std::optional<int>> inserts{std::nullopt}, plates{std::nullopt};
  if (!o.inserts.empty()) inserts.assign({});
  for (int v : o.inserts.empty() ? std::vector<int>{} : parse_count_set(o.inserts, "--inserts")) inserts.push_back(v);
  if (!o.plates.empty()) plates.assign({});
  for (int v : o.plates.empty() ? std::vector<int>{} : parse_count_set(o.plates, "--plates")) plates.push_back(v);
  const std::vector<std::string> methods = parse_method_list(o.methods, "--method", packing_method_names());
  const std::string preset = !o.scene.scene_file.empty() ? fs::path(o.scene.scene_file).stem().string()
                             : o.scene.preset.empty()    ? std::string("default")
                                                         : o.scene.preset;

  // Build every design's scene first: a bad command line stops here, before anything is written. A
  // design the geometry cannot hold (too many plates for the particles, ...) is reported, not fatal.
  std::vector<Job> jobs;
  std::optional<InputError> first_error;
  int buildable = 0;
  for (const SweepJob& spec : sweep_jobs(inserts, plates, methods)) {
    Job job{spec, job_key(spec), std::nullopt, std::nullopt, false};
    SceneOptions so = o.scene;
    so.inserts = spec.inserts;
    so.plates = spec.plates;
    try {
      job.scene = load_scene(so);
      ++buildable;
    } catch (const InputError& e) {
      if (e.key().rfind("--", 0) == 0) throw;  // the command line itself is wrong
      if (!first_error) first_error = e;
      job.record = failed_record(job, preset, e.what());
    }
    jobs.push_back(std::move(job));
  }
  if (buildable == 0 && first_error) throw *first_error;

  const fs::path dir(o.out), designs = dir / "designs", args_file = dir / "sweep_args.json";
  const nlohmann::json args = arguments_json(o, sweep, inserts, plates, methods);
  if (fs::exists(args_file)) {
    const std::optional<nlohmann::json> saved = read_json(args_file);
    const std::string diff = saved ? first_difference(*saved, args) : std::string("its sweep_args.json is unreadable");
    if (!diff.empty())
      throw InputError("--out", o.out + " holds a sweep with other arguments (" + diff +
                                    "); rerun with the same arguments to resume, or choose another directory");
  } else {
    check_output_dir(o.out, "sweep");  // the rules every command's --out follows
  }

  // Reuse saved jobs; a saved job made from another scene means the directory belongs to another sweep.
  int resumed = 0;
  for (Job& job : jobs) {
    const std::optional<nlohmann::json> saved = read_json(designs / (job.key + ".json"));
    if (!saved) continue;
    SweepRecord r;
    try {
      r = sweep_record_from_json(*saved);
    } catch (const nlohmann::json::exception&) {
      continue;  // incomplete record: pack again
    }
    const nlohmann::json scene = job.scene ? to_json(*job.scene) : nlohmann::json(nullptr);
    if (job.scene && r.scene != scene)
      throw InputError("--out", (designs / (job.key + ".json")).string() +
                                    " was packed from another scene (" + first_difference(r.scene, scene) +
                                    "); use another directory for this sweep");
    if (r.retryable) continue;  // packed before but not analysed: pack again
    job.record = r;
    if (job.scene) ++resumed;
  }

  fs::create_directories(designs);
  remove_stale_stages(dir);
  remove_stale_stages(designs);
  if (!fs::exists(args_file)) {
    write_file_atomically(dir / kOutputMarker, "sweep\n");
    write_file_atomically(args_file, args.dump(2) + "\n");
  }
  for (Job& job : jobs)  // designs that cannot be built are saved too, so the directory is complete
    if (!job.scene && !fs::exists(designs / (job.key + ".json"))) save_record(designs, *job.record);

  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (!jobs[k].record) pending.push_back(k);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(pending.size(), o.threads > 0 ? static_cast<std::size_t>(o.threads) : cores);
  std::cerr << "packbed: sweep: " << jobs.size() << " jobs, " << pending.size() << " to pack on " << workers
            << " worker" << (workers == 1 ? "" : "s") << ", " << resumed << " resumed from " << designs.string()
            << "\n";

  // A terminal gets the bar; a log gets the one line per design written below.
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const Progress progress = terminal ? make_progress_bar("sweep", 1) : Progress{};
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex log;
  auto work = [&] {
    // One thread per design: the porosity layer's OpenMP loops stay serial too, so every result is
    // independent of how the designs were scheduled.
    omp_set_num_threads(1);
    for (std::size_t n = next++; n < pending.size(); n = next++) {
      Job& job = jobs[pending[n]];
      SweepRecord r;
      try {
        const PackRun run = pack_and_analyse(*job.scene, job.spec.method, 1, nullptr, table_analysis());
        r = sweep_record(run, job.key, preset);
      } catch (const InputError& e) {
        r = failed_record(job, preset, e.what());
      } catch (const std::exception& e) {
        r = failed_record(job, preset, std::string("failed: ") + e.what());
        job.transient_failure = true;
      }
      // Through JSON, exactly as a resumed run will read it back.
      r = sweep_record_from_json(to_json(r));
      if (!job.transient_failure) {
        try {
          save_record(designs, r);
        } catch (const std::exception& e) {  // e.g. a full disk: this design is packed again on a rerun
          r = failed_record(job, preset, std::string("failed: ") + e.what());
          job.transient_failure = true;
        }
      }
      if (job.transient_failure || r.retryable) {
        std::lock_guard<std::mutex> lock(log);
        std::cerr << "\npackbed: sweep: " << job.key << " " << r.error << "\n";
      }
      job.record = r;
      const std::size_t finished = ++done;
      if (!terminal) {
        std::lock_guard<std::mutex> lock(log);
        std::cerr << "packbed: sweep: " << finished << "/" << pending.size() << " " << job.key
                  << (r.ok ? " porosity " + std::to_string(r.porosity_mean) : " not packed: " + r.error) << "\n";
      }
      if (progress) progress(static_cast<std::int64_t>(finished), static_cast<std::int64_t>(pending.size()));
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  if (workers > 0) work();
  for (std::thread& t : pool) t.join();

  std::vector<SweepRecord> records;
  int failed = 0, transient = 0, retryable = 0;
  for (const Job& job : jobs) {
    records.push_back(*job.record);
    failed += !job.record->ok;
    transient += job.transient_failure;
    retryable += job.record->retryable;
  }
  const SweepTable table = make_sweep_table(records);
  write_sweep_text(std::cout, table);
  std::ostringstream csv, md, svg, json;
  write_sweep_csv(csv, table);
  md << "# packbed sweep: " << preset << "\n\n";
  write_sweep_markdown(md, table);
  svg << sweep_svg(table);
  nlohmann::json summary = sweep_json(table);
  summary["arguments"] = args;
  json << summary.dump(2) << '\n';
  write_file_atomically(dir / "sweep.csv", csv.str());
  write_file_atomically(dir / "sweep.md", md.str());
  write_file_atomically(dir / "sweep.svg", svg.str());
  write_file_atomically(dir / "sweep.json", json.str());
  std::cerr << "packbed: sweep: packed " << pending.size() - static_cast<std::size_t>(transient) << " now, "
            << resumed << " resumed, " << failed << " not packed or not analysed\n";
  if (transient > 0)
    throw std::runtime_error(std::to_string(transient) + " design(s) failed (see above); rerun the same command to retry them");
  if (retryable > 0)
    throw RunFailure(std::to_string(retryable) + " design(s) were packed but could not be analysed (see above); "
                     "rerun the same command to retry them",
                     kExitAnalysisFailed);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand("sweep", "pack every design of an insert x plate grid; ranked table, CSV, plot");
  SceneOptions& s = o->scene;
  auto* scene = sweep->add_option("--scene", s.scene_file, "scene file (TOML) the grid varies");
  auto* preset = sweep->add_option("--preset", s.preset, "built-in scene the grid varies: b, e, f, g (or any preset)");
  scene->excludes(preset);
  preset->excludes(scene);
  sweep->add_option("--inserts", o->inserts, "insert counts: a range 0..7, a list 0,3,6, or both");
  sweep->add_option("--plates", o->plates, "plate counts: a range or a list, e.g. 0,4,8,16");
  sweep->add_option("--method", o->methods, joined(packing_method_names()) + " or a comma list (default " + o->methods + ")");
  add_scene_overrides(*sweep, s);
  add_threads_option(*sweep, o->threads, "designs packed at once (0 = all cores); each run is single-threaded");
  sweep->add_option("--out", o->out, "directory for sweep.csv/.md/.json/.svg and the per-design records")->required();
  sweep->callback([o, sweep] { run_sweep(*o, *sweep); });
}

}  // namespace packbed
