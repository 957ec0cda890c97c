// `packbed compare`: the same scene and seed through several methods, one table of porosity, error
// and speed against the reference method. Parse -> load scene -> run each -> write; no physics here.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "app/commands.hpp"
#include "app/compare_table.hpp"
#include "report/svg_plot.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/seed_runs.hpp"
#include "app/sweep_grid.hpp"
#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/packing_io.hpp"
#include "core/size_distribution.hpp"
#include "core/wall_clock.hpp"
#include "packers/dem/liggghts_deck.hpp"

namespace packbed {
namespace {

namespace fs = std::filesystem;

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

// Empty when liggghts can run here; otherwise why not (the note shown in the table).
std::string liggghts_skip_note() {
  if (!on_path("liggghts")) return "skipped: the liggghts program is not on PATH";
  return "";
}

// LIGGGHTS ran but gave no packing: the other methods' results are still written.
struct LiggghtsFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The exported deck run by the installed LIGGGHTS (one process) in a scratch directory, its final dump
// read back and analysed like our own packings. The deck directory is returned for the output.
PackRun run_liggghts(const Scene& scene, const fs::path& deck_dir) {
  PackRun run;
  run.scene = scene;
  run.method = "liggghts";
  fs::create_directories(deck_dir);
  write_liggghts_deck(scene, draw_radii(scene), deck_dir.string());
  const auto start = std::chrono::steady_clock::now();
  const std::string command = "cd '" + deck_dir.string() + "' && liggghts -echo none -log log.liggghts -in in.packbed "
                              "> liggghts.out 2>&1";
  const int status = std::system(command.c_str());
  run.pack_s = seconds_since(start);
  if (status != 0 || !fs::exists(deck_dir / "packing.dump"))
    throw LiggghtsFailed("failed: liggghts " +
                         (status != 0 ? "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)
                                      : std::string("wrote no packing.dump")) +
                         " (its output: liggghts/deck/liggghts.out)");
  run.packing = read_packing((deck_dir / "packing.dump").string());
  run.method_report = {{"deck", "in.packbed"}, {"program", "liggghts"}};
  const auto analyse_start = std::chrono::steady_clock::now();
  run.analysis = analyse(run.packing, scene);
  run.analyse_s = seconds_since(analyse_start);
  return run;
}

std::string profiles_svg(const std::vector<const PackRun*>& runs) {
  std::vector<PlotSeries> series;
  for (const PackRun* analysed : runs) {
    const PackRun& run = *analysed;
    PlotSeries s;
    s.label = run.method;
    for (const porosity::ProfilePoint& p : run.analysis.profile) {
      s.x.push_back(p.distance);
      s.y.push_back(p.porosity);
    }
    series.push_back(std::move(s));
  }
  return plot_svg(series, {"Radial porosity profiles", "distance from outer wall [mm]", "porosity", 1e3,
                                   0.0, 1.0});
}

}  // namespace

void add_compare_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string methods = joined(packing_method_names(), ","), out;
    int threads = 0, repeat = 1;
  };
  auto options = std::make_shared<Options>();
  CLI::App* compare = app.add_subcommand(
      "compare", "pack the same scene and seed with several methods; porosity, error and speed-up against dem");
  add_scene_options(*compare, options->scene);
  compare->add_option("--methods", options->methods,
                      "comma-separated: " + joined(compare_methods()) + " (default " + options->methods + ")");
  add_threads_option(*compare, options->threads, "threads per run (0 = all cores)");
  compare->add_option("--repeat", options->repeat,
                      "pour each method K times (seeds seed .. seed+K-1): porosity over the seeds, the error with "
                      "its standard error and whether it is within noise; further seeds in <method>_seed_S/");
  compare->add_option("--out", options->out, "write compare.md, compare.csv, profiles.svg and <method>/ here")
      ->required();
  compare->callback([options] {
    const std::vector<std::string> methods = parse_method_list(options->methods, "--methods", compare_methods());
    check_repeat(options->repeat);
    const Scene scene = load_scene(options->scene);
    check_output_dir(options->out, "compare");
    for (const Note& a : scene.assumptions) std::cerr << "packbed: assumed: " << a.text << "\n";
    for (const Note& w : scene.warnings) std::cerr << "packbed: warning: " << w.text << "\n";

    std::vector<PackRun> runs;
    std::vector<CompareEntry> entries;
    fs::path deck;  // where liggghts ran, if it did
    for (const std::string& method : methods) {
      if (method == "liggghts") {
        const std::string note = liggghts_skip_note();
        if (!note.empty()) {
          std::cerr << "packbed: compare: liggghts " << note << "\n";
          entries.push_back(skipped_entry(method, note));
          continue;
        }
        deck = fs::temp_directory_path() / ("packbed_liggghts_" + std::to_string(::getpid()));
        std::cerr << "packbed: compare: running the exported deck with liggghts in " << deck.string() << "\n";
        try {
          runs.push_back(run_liggghts(scene, deck));
          entries.push_back(compare_entry(runs.back()));
        } catch (const LiggghtsFailed& e) {
          std::cerr << "packbed: compare: " << e.what() << "\n";
          entries.push_back(skipped_entry(method, e.what()));
        }
        continue;
      }
      std::cerr << "packbed: compare: packing with " << method << "\n";
      std::vector<PackRun> seed_runs;
      if (options->repeat == 1)
        seed_runs.push_back(pack_and_analyse(scene, method, options->threads, make_progress_bar(method)));
      else
        seed_runs = pack_seeds(scene, method, options->repeat, options->threads);
      if (seed_runs.size() > 1) seed_runs.front().ensemble = ensemble_json(seed_runs);
      print_analysis_warnings(seed_runs.front().analysis);
      if (seed_runs.front().analysis_error.empty())
        entries.push_back(compare_entry(seed_runs));
      else
        entries.push_back(skipped_entry(method, "analysis failed: " + seed_runs.front().analysis_error));
      for (PackRun& r : seed_runs) runs.push_back(std::move(r));
    }
    const CompareTable table = make_compare_table(entries);
    std::cout << "scene " << scene.name << ", seed " << scene.seed << "\n";
    write_compare_text(std::cout, table);

    // Everything or nothing: the method directories, the summary files and the LIGGGHTS deck go into
    // one stage that replaces the output directory at once.
    OutputDir out(options->out, "compare");
    std::vector<const PackRun*> analysed;
    for (const PackRun& run : runs) {
      // The first seed in <method>/, further seeds beside it.
      const bool first_seed = run.scene.seed == scene.seed;
      write_run_files(out, run.method + (first_seed ? "" : "_seed_" + std::to_string(run.scene.seed)) + "/", run);
      if (run.analysis_error.empty() && first_seed) analysed.push_back(&run);
    }
    write_compare_csv(out.file("compare.csv"), table);
    std::ostream& md = out.file("compare.md");
    md << "# packbed compare: scene " << scene.name << ", seed " << scene.seed << "\n\n";
    write_compare_markdown(md, table);
    out.file("profiles.svg") << profiles_svg(analysed);
    if (!deck.empty()) {  // keep the deck and LIGGGHTS' log beside the run (also when liggghts failed)
      std::error_code ec;
      fs::copy(deck, fs::path(out.directory("liggghts")) / "deck", fs::copy_options::recursive, ec);
      fs::remove_all(deck, ec);
    }
    out.commit();
    const int code = report_run_errors(runs);
    if (code != 0) throw RunFailure("compare: a method's run fell short (see above); its packing is written", code);
  });
}

}  // namespace packbed
