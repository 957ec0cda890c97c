// `packbed analyse FILE [scene options] --out DIR`: the porosity layer on a packing from a file
// (our CSV, a LIGGGHTS/LAMMPS dump, or whitespace x y z r).
#include <chrono>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "core/input_error.hpp"
#include "core/packing_io.hpp"

namespace packbed {

void add_analyse_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string file, out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("analyse", "porosity and structure of a packing read from a file");
  cmd->add_option("file", options->file, "particles: CSV x,y,z,r, LIGGGHTS/LAMMPS dump, or x y z r")
      ->required();
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--out", options->out, "write report.json, profile.csv, rdf.csv and plots here");
  cmd->callback([options] {
    PackRun run;
    run.scene = load_scene(options->scene);
    if (!options->out.empty()) check_output_dir(options->out, "analyse");
    run.method = "input";
    run.packing = read_packing(options->file);
    if (run.packing.size() == 0) throw InputError(options->file, "no particles in the file");
    const auto start = std::chrono::steady_clock::now();
    run.analysis = analyse(run.packing, run.scene);
    run.analyse_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
