#pragma once
// The whole `packbed` command line: every command registered, parsed and run, errors turned into
// exit codes. Kept out of main.cpp so that CLI11, the costliest header to compile, is compiled with
// the other commands rather than once more on its own.
#include <string>
#include <vector>

namespace packbed {

// Runs the command line `args` (without the program name) and returns the exit code; `packbed
// resume` runs a saved one through it.
int run_command_line(const std::vector<std::string>& args);

}  // namespace packbed
