#pragma once
// The subcommands of `packbed`, one add_*_command per app/command_*.cpp.
#include <CLI/CLI.hpp>
#include <string>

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

// The root run `packbed --method drop|dem|rigid ... [--repeat K]`: pack (K seeds), analyse, print a
// summary, write `out` if given. Implemented in app/command_pack.cpp.
int run_pack(const SceneOptions& options, const std::string& method, int threads, const std::string& out, int repeat);

}  // namespace packbed
