// `packbed sweep`: every design of an insert x plate grid, packed by one or two methods, spread over
// the cores; a ranked table, CSV, JSON and a plot. Resumable: each finished job is saved at once in
// DIR/designs/<key>.json and a rerun with the same arguments only packs what is missing. Or the same
// grid as jobs for a cluster (--emit-jobs) and their results gathered (--collect), app/sweep_jobs.hpp;
// --fit adds the wall correlation fitted to the results.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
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
#include "app/seed_runs.hpp"
#include "app/sweep_grid.hpp"
#include "app/sweep_jobs.hpp"
#include "app/sweep_record.hpp"
#include "app/sweep_table.hpp"
#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/number_text.hpp"
#include "core/scene_echo.hpp"
#include "porosity/cell_gap.hpp"
#include "porosity/wall_correlation_fit.hpp"

namespace packbed {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  SceneOptions scene;  // inserts and plates stay empty: they come from the grid
  // Screening packs with rigid unless told otherwise: dem's numbers in a fraction of its time.
  std::string inserts, plates, methods = "rigid", out;
  std::string emit_jobs, collect;  // DIR of the jobs for a cluster; DIR to gather them from
  int threads = 0;
  int repeat = 1;  // seeds per design
  bool fit = false;
};

// Only emitted jobs run LIGGGHTS (the deck needs it under MPI, on the cluster).
constexpr const char* kLiggghts = "liggghts";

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
  if (o.repeat > 1) args["repeat"] = o.repeat;  // absent for one seed: sweeps saved before --repeat resume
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

// The grid resolved: every job with its scene, before anything is packed or written.
struct Grid {
  std::vector<Job> jobs;
  std::vector<std::string> methods;
  std::string preset;
  nlohmann::json args;
};

std::vector<std::string> sweep_methods(const SweepOptions& o) {
  std::vector<std::string> allowed = packing_method_names();
  allowed.push_back(kLiggghts);
  std::vector<std::string> methods = parse_method_list(o.methods, "--method", allowed);
  const bool liggghts = std::find(methods.begin(), methods.end(), kLiggghts) != methods.end();
  if (o.emit_jobs.empty() && liggghts)
    throw InputError("--method", "liggghts runs only as emitted jobs (--emit-jobs DIR): each job runs the exported "
                                 "deck under mpirun on the cluster");
  if (liggghts && o.repeat > 1)
    throw InputError("--repeat", "not with liggghts jobs (one deck per job): emit one sweep per --seed instead");
  return methods;
}

// Build every design's scene first: a bad command line stops here, before anything is written. A
// design the geometry cannot hold (too many plates for the particles, ...) is reported, not fatal.
Grid build_grid(const SweepOptions& o, const CLI::App& sweep) {
  std::vector<std::optional<int>> inserts{std::nullopt}, plates{std::nullopt};
  if (!o.inserts.empty()) inserts.assign({});
  for (int v : o.inserts.empty() ? std::vector<int>{} : parse_count_set(o.inserts, "--inserts")) inserts.push_back(v);
  if (!o.plates.empty()) plates.assign({});
  for (int v : o.plates.empty() ? std::vector<int>{} : parse_count_set(o.plates, "--plates")) plates.push_back(v);
  Grid g;
  g.methods = sweep_methods(o);
  g.preset = !o.scene.scene_file.empty() ? fs::path(o.scene.scene_file).stem().string()
             : o.scene.preset.empty()    ? std::string("default")
                                         : o.scene.preset;
  const std::vector<std::string>& methods = g.methods;
  const std::string& preset = g.preset;
  std::vector<Job>& jobs = g.jobs;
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
  g.args = arguments_json(o, sweep, inserts, plates, methods);
  return g;
}

// The fit needs kWallFitMinPoints designs with inserts and D'/d <= 8 of the fitted method; whether the
// grid has them is known from the scene plans, so a grid too small for it stops before packing.
void check_fit_possible(const Grid& g) {
  const std::string& method = g.methods.front();
  int usable = 0;
  for (const Job& job : g.jobs)
    if (job.spec.method == method && job.scene && job.scene->inserts.count > 0 &&
        porosity::planned_gap_over_d(*job.scene) <= porosity::kWallFitMaxGapOverD)
      ++usable;
  if (usable < porosity::kWallFitMinPoints)
    throw InputError("--fit", "the grid has " + std::to_string(usable) + " design" + (usable == 1 ? "" : "s") +
                                  " with inserts and D'/d <= " + number_text(porosity::kWallFitMaxGapOverD) +
                                  " (method " + method + "); the fit of 3 parameters needs at least " +
                                  std::to_string(porosity::kWallFitMinPoints) + ": widen --inserts (e.g. 1..6)");
}

// The sweep's table analysis plus the structure stage (without Laguerre): its order detection (q6)
// is what `--fit` leaves ordered beds out by, and a resumed sweep must have it whether or not the
// first run asked for the fit.
AnalysisOptions sweep_analysis() {
  AnalysisOptions a = table_analysis();
  a.structure = true;
  a.laguerre = false;
  return a;
}

// The tables of a finished (or collected) sweep: printed, then sweep.csv/.md/.json/.svg into `dir`,
// each file atomically. `missing`: the jobs not collected (null for a sweep run here).
SweepTable write_sweep_outputs(const fs::path& dir, const std::string& preset, const std::vector<SweepRecord>& records,
                               const nlohmann::json& args, const std::optional<std::string>& fit_method,
                               const nlohmann::json& missing, OutputDir* staged = nullptr) {
  SweepTable table = make_sweep_table(records);
  if (fit_method) table.fit = fit_sweep(table, *fit_method);
  write_sweep_text(std::cout, table);
  std::ostringstream csv, md, svg, json;
  write_sweep_csv(csv, table);
  md << "# packbed sweep: " << preset << "\n\n";
  write_sweep_markdown(md, table);
  svg << sweep_svg(table);
  nlohmann::json summary = sweep_json(table);
  summary["arguments"] = args;
  if (!missing.is_null()) summary["missing"] = missing;
  json << summary.dump(2) << '\n';
  const std::vector<std::pair<const char*, std::string>> files = {
      {"sweep.csv", csv.str()}, {"sweep.md", md.str()}, {"sweep.svg", svg.str()}, {"sweep.json", json.str()}};
  for (const auto& [name, text] : files) {
    if (staged) staged->file(name) << text;
    else write_file_atomically(dir / name, text);
  }
  return table;
}

// After the tables are written: a fit that was asked for but could not be made is an error of the run.
void check_fit_made(const SweepTable& table) {
  if (table.fit && !table.fit->fit.ok)
    throw RunFailure("--fit: no fit of the " + table.fit->method + " porosities: " + table.fit->fit.error +
                         " (the tables are written)",
                     kExitAnalysisFailed);
}

void run_sweep(const SweepOptions& o, Grid& g) {
  std::vector<Job>& jobs = g.jobs;
  const std::string& preset = g.preset;
  const nlohmann::json& args = g.args;
  const fs::path dir(o.out), designs = dir / "designs", args_file = dir / "sweep_args.json";
  if (fs::exists(args_file)) {
    const std::optional<nlohmann::json> saved = read_json_file(args_file);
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
    const std::optional<nlohmann::json> saved = read_json_file(designs / (job.key + ".json"));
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
        if (o.repeat > 1) {
          r = sweep_record(pack_seeds(*job.scene, job.spec.method, o.repeat, 1, sweep_analysis(), false), job.key, preset);
        } else {
          r = sweep_record(pack_and_analyse(*job.scene, job.spec.method, 1, nullptr, sweep_analysis()), job.key, preset);
        }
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
  const SweepTable table = write_sweep_outputs(dir, preset, records, args,
                                               o.fit ? std::optional<std::string>(g.methods.front()) : std::nullopt,
                                               nullptr);
  std::cerr << "packbed: sweep: packed " << pending.size() - static_cast<std::size_t>(transient) << " now, "
            << resumed << " resumed, " << failed << " not packed or not analysed\n";
  if (transient > 0)
    throw std::runtime_error(std::to_string(transient) + " design(s) failed (see above); rerun the same command to retry them");
  if (retryable > 0)
    throw RunFailure(std::to_string(retryable) + " design(s) were packed but could not be analysed (see above); "
                     "rerun the same command to retry them",
                     kExitAnalysisFailed);
  check_fit_made(table);
}

void emit_jobs(const SweepOptions& o, const Grid& g) {
  std::vector<EmittedJob> jobs;
  for (const Job& job : g.jobs) {
    const std::string design = job.key.substr(0, job.key.rfind('_'));
    jobs.push_back({job.key, design, job.spec.method, job.scene, job.scene ? std::nullopt : job.record});
  }
  const int threads = o.threads > 0 ? o.threads : 1;
  emit_sweep_jobs({o.emit_jobs, g.preset, g.args, threads, o.repeat, o.fit}, jobs);
  std::size_t runnable = 0;
  for (const EmittedJob& job : jobs) runnable += job.scene.has_value();
  std::cerr << "packbed: sweep: " << runnable << " jobs emitted into " << o.emit_jobs << " (" << jobs.size() - runnable
            << " designs cannot be built); run them with: sbatch slurm.sh (from that folder) or sh parallel.sh, "
               "then: packbed sweep --collect " << o.emit_jobs << "\n";
}

void collect_jobs(const SweepOptions& o) {
  const fs::path dir(o.collect);
  const CollectedSweep c = collect_sweep_jobs(dir);
  const bool into_dir = o.out.empty();
  if (!into_dir) check_output_dir(o.out, "sweep");
  std::optional<OutputDir> staged;
  if (!into_dir) staged.emplace(o.out, "sweep");
  const bool fit = o.fit || c.fit;
  const SweepTable table = write_sweep_outputs(into_dir ? dir : fs::path(o.out), c.preset, c.records, c.arguments,
                                               fit ? std::optional<std::string>(c.methods.front()) : std::nullopt,
                                               c.missing, staged ? &*staged : nullptr);
  if (staged) staged->commit();
  std::cerr << "packbed: sweep: collected " << c.records.size() << " of " << c.records.size() + c.missing.size()
            << " jobs from " << dir.string() << "\n";
  for (std::size_t k = 0; k < c.missing.size(); ++k)
    std::cerr << "packbed: sweep: missing " << c.missing[k] << ": " << c.missing_reasons[k] << "\n";
  if (!c.missing.empty())
    throw RunFailure(std::to_string(c.missing.size()) + " job(s) missing (" + joined(c.missing) +
                         "); the tables hold the others: run the missing jobs and collect again",
                     kExitJobsMissing);
  int retryable = 0;
  for (const SweepRecord& r : c.records) retryable += r.retryable;
  if (retryable > 0)
    throw RunFailure(std::to_string(retryable) + " job(s) were packed but could not be analysed; delete their runs/ "
                     "folders, run them again and collect again",
                     kExitAnalysisFailed);
  check_fit_made(table);
}

// The three ways to run: pack here (--out), emit jobs (--emit-jobs), gather them (--collect).
void check_modes(const SweepOptions& o, const CLI::App& sweep) {
  if (!o.emit_jobs.empty() && !o.collect.empty())
    throw InputError("--emit-jobs", "cannot be combined with --collect: emit the jobs, run them, then collect them "
                                    "with a second command");
  if (!o.collect.empty()) {
    for (const CLI::Option* opt : sweep.get_options()) {
      const std::string name = opt->get_name(false, true);
      if (opt->count() > 0 && (name == "--scene" || name == "--preset" || name == "--inserts" || name == "--plates" ||
                               name == "--method" || name == "--threads" || opt->get_group() == kOverridesGroup))
        throw InputError(name, "not with --collect: the grid and its scene are read from the emitted folder");
    }
    return;
  }
  if (!o.emit_jobs.empty() && !o.out.empty())
    throw InputError("--out", "not with --emit-jobs: the jobs go into the --emit-jobs folder, and --collect writes "
                              "the tables there");
  if (o.emit_jobs.empty() && o.out.empty())
    throw InputError("--out", "required: the directory for sweep.csv/.md/.json/.svg (or --emit-jobs DIR to write "
                              "cluster jobs, --collect DIR to gather them)");
}

void run_command(const SweepOptions& o, const CLI::App& sweep) {
  check_modes(o, sweep);
  check_repeat(o.repeat);
  if (!o.collect.empty()) return collect_jobs(o);
  Grid g = build_grid(o, sweep);
  if (o.fit) check_fit_possible(g);
  if (!o.emit_jobs.empty()) return emit_jobs(o, g);
  run_sweep(o, g);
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
  sweep->add_option("--method", o->methods, joined(packing_method_names()) + " or a comma list (default " + o->methods + "); liggghts with --emit-jobs");
  add_scene_overrides(*sweep, s);
  add_threads_option(*sweep, o->threads,
                     "designs packed at once (0 = all cores); each run is single-threaded. With --emit-jobs: "
                     "threads of each job (default 1)");
  sweep->add_option("--out", o->out, "directory for sweep.csv/.md/.json/.svg and the per-design records; with "
                                     "--collect: write the tables here instead of into the collected folder");
  sweep->add_option("--emit-jobs", o->emit_jobs,
                    "instead of packing: write one scene and one job per design into this new folder, with "
                    "slurm.sh (job array), parallel.sh and jobs.txt; --method liggghts exports LIGGGHTS decks");
  sweep->add_option("--collect", o->collect,
                    "gather the finished jobs of an --emit-jobs folder into sweep.csv/.md/.json/.svg there (exit "
                    + std::to_string(kExitJobsMissing) + " naming the missing ones, the tables hold the rest)");
  sweep->add_option("--repeat", o->repeat,
                    "pour every design K times (seeds seed .. seed+K-1) and rank by the mean over the seeds; a design "
                    "within noise of the next (difference below twice its standard error) is marked");
  sweep->add_flag("--fit", o->fit,
                  "fit eps = eps_inf + A exp(-B D'/d) to the first method's designs with inserts, D'/d <= 8, "
                  "ordered ones left out (sweep.json \"fit\", sweep.md, sweep.svg); read by packbed estimate --fit");
  sweep->callback([o, sweep] { run_command(*o, *sweep); });
}

}  // namespace packbed
