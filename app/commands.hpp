#pragma once
// The subcommands of `packbed`, one add_*_command per app/command_*.cpp.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/scene_options.hpp"

namespace packbed {

// `packbed check [scene options] [--json] [--out DIR]`: the resolved scene as TOML (or JSON) on stdout.
void add_check_command(CLI::App& app);
void add_analyse_command(CLI::App& app);
void add_compare_command(CLI::App& app);  // app/command_compare.cpp
void add_sweep_command(CLI::App& app);    // app/command_sweep.cpp
void add_calibrate_command(CLI::App& app);  // app/command_calibrate.cpp
void add_export_command(CLI::App& app);     // app/command_export.cpp
void add_slice_command(CLI::App& app);      // app/command_slice.cpp
void add_estimate_command(CLI::App& app);   // app/command_estimate.cpp

// `packbed resume DIR [--threads N]`: runs the checkpointed command of DIR again from its checkpoint
// (app/run_checkpoint.hpp) through `run_command_line`, whose exit code goes to `exit_code`.
void add_resume_command(CLI::App& app, int (*run_command_line)(const std::vector<std::string>& args), int& exit_code);

// The root run `packbed --method drop|dem|rigid ... [--repeat K]`: pack (K seeds), analyse, print a
// summary, write `out` if given; a dem run with --out checkpoints (app/run_checkpoint.hpp).
struct PackCommand {
  SceneOptions scene;
  std::string method, out;
  int threads = 0, repeat = 1;
  double checkpoint_every = 300;  // [s] of wall time; 0 = no checkpoints
  bool checkpoint_every_given = false;
  bool resume = false;             // continue from out's checkpoint (packbed resume)
  std::vector<std::string> args;   // the command line, kept in the checkpoint
};
// Implemented in app/command_pack.cpp.
int run_pack(const PackCommand& command);

}  // namespace packbed
