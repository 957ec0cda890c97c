// `packbed resume DIR [--threads N]`: the checkpointed command of DIR (app/run_checkpoint.hpp) run
// again in its working directory with --resume, so it continues the pour where the checkpoint stands.
#include <unistd.h>

#include <algorithm>
#include <memory>

#include "app/commands.hpp"
#include "app/run_checkpoint.hpp"
#include "core/input_error.hpp"

namespace packbed {
namespace {

// The arguments without any --threads (separate or joined value): the resume's own count replaces it.
std::vector<std::string> without_threads(const std::vector<std::string>& args) {
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--threads") {
      ++k;
      continue;
    }
    if (args[k].rfind("--threads=", 0) == 0) continue;
    kept.push_back(args[k]);
  }
  return kept;
}

}  // namespace

void add_resume_command(CLI::App& app, int (*run_command_line)(const std::vector<std::string>& args), int& exit_code) {
  struct Options {
    std::string dir;
    int threads = -1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("resume", "continue a dem run stopped by SIGINT/SIGTERM (or killed after a "
                                               "checkpoint) from its checkpoint; it ends with the same packing");
  cmd->add_option("dir", o->dir, "the --out directory of the stopped run")->required();
  cmd->add_option("--threads", o->threads, "threads for the rest of the run (default: the run's own; any count gives the same packing)")
      ->check(CLI::Range(0, 1024));
  cmd->callback([o, run_command_line, &exit_code] {
    const SavedRun saved = read_saved_run(o->dir);
    if (!saved.cwd.empty() && ::chdir(saved.cwd.c_str()) != 0)
      throw InputError("resume", "cannot enter the run's working directory " + saved.cwd);
    std::vector<std::string> args = o->threads >= 0 ? without_threads(saved.args) : saved.args;
    if (o->threads >= 0) {
      args.push_back("--threads");
      args.push_back(std::to_string(o->threads));
    }
    args.push_back("--resume");
    exit_code = run_command_line(args);
  });
}

}  // namespace packbed
