// `packbed analyse FILE [scene options] --out DIR`: the porosity layer on a packing from a file
// (our CSV, a LIGGGHTS/LAMMPS dump, or whitespace x y z r).
#include <chrono>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "core/input_error.hpp"
#include "core/packing_io.hpp"
#include "core/wall_clock.hpp"

namespace packbed {

void add_analyse_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string file, out;
    bool strict = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("analyse", "porosity and structure of a packing read from a file");
  cmd->add_option("file", options->file, "particles: CSV x,y,z,r, LIGGGHTS/LAMMPS dump, or x y z r")
      ->required();
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--out", options->out, "write report.json, profile.csv, rdf.csv and plots here");
  cmd->add_flag("--strict", options->strict,
                "fail (exit 2, nothing written) when the packing has faults: spheres outside the container, "
                "deep in a wall or deep in each other");
  cmd->callback([options] {
    PackRun run;
    run.scene = load_scene(options->scene);
    if (!options->out.empty()) check_output_dir(options->out, "analyse");
    run.method = "input";
    run.packing = read_packing(options->file);
    if (run.packing.size() == 0) throw InputError(options->file, "no particles in the file");
    const auto start = std::chrono::steady_clock::now();
    AnalysisOptions stages;
    stages.progress = make_progress_bar("analyse", 1);
    run.analysis = analyse(run.packing, run.scene, stages);
    run.analyse_s = seconds_since(start);
    if (options->strict && run.analysis.faults.any()) {
      std::string reasons;
      for (const std::string& m : run.analysis.faults.messages(run.analysis.spheres)) reasons += (reasons.empty() ? "" : "; ") + m;
      throw InputError(options->file, "--strict: " + reasons);
    }
    print_analysis_warnings(run.analysis);
    run.method_report = {{"file", options->file}};
    print_summary(std::cout, run);
    if (!options->out.empty()) {
      OutputDir out(options->out, "analyse");
      write_analysis_files(out, run);
      out.commit();
    }
  });
}

}  // namespace packbed
