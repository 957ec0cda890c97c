// `packbed --method NAME` (app/pack_run.cpp lists the methods): load scene → pack → analyse → write. No physics here.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/run_checkpoint.hpp"
#include "app/seed_runs.hpp"
#include "app/scene_options.hpp"
#include "core/input_error.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {
namespace {

// Checkpoints for a single dem run with --out (every checkpoint_every seconds and on SIGINT/SIGTERM);
// the flag given where it cannot apply is an error. With resume, the scene must be the checkpoint's.
RunControl checkpoint_control(const PackCommand& c, const Scene& scene) {
  const bool checkpoints = packing_method(c.method).checkpoints;
  if (c.checkpoint_every_given) {
    if (!checkpoints) throw InputError("--checkpoint-every", "only dem runs write checkpoints");
    if (c.out.empty()) throw InputError("--checkpoint-every", "needs --out DIR (the checkpoint is kept beside it)");
    if (c.repeat > 1) throw InputError("--checkpoint-every", "not with --repeat (one checkpoint per run)");
    if (!(c.checkpoint_every >= 0)) throw InputError("--checkpoint-every", "must be >= 0 seconds (0 = none)");
  }
  RunControl control;
  if (c.resume) {
    if (!checkpoints || c.out.empty() || c.repeat > 1)
      throw InputError("resume", "only a dem run with --out and without --repeat has a checkpoint");
    if (read_saved_run(c.out).scene != to_json(scene))
      throw InputError("resume", "the scene is no longer the one checkpointed (a scene file or preset changed since); "
                                 "run the command again without resume");
  }
  if (checkpoints && !c.out.empty() && c.repeat == 1 && (c.checkpoint_every > 0 || c.resume)) {
    control.checkpoints = {checkpoint_state_file(c.out), c.checkpoint_every, c.resume};
    std::error_code ec;
    if (c.resume && !std::filesystem::exists(control.checkpoints.path, ec)) {
      // Killed before its first checkpoint: nothing was saved, so the pour starts again.
      std::cerr << "packbed: note: " << c.out << " was stopped before its first checkpoint; pouring from the start\n";
      control.checkpoints.resume = false;
    }
    if (!c.resume && start_checkpoint(c.out, c.args, scene))
      std::cerr << "packbed: note: replaced the checkpoint of an earlier, unfinished run of " << c.out << "\n";
  }
  return control;
}

}  // namespace

int run_pack(const PackCommand& c) {
  check_repeat(c.repeat);
  const Scene scene = load_scene(c.scene);
  if (!c.out.empty()) check_output_dir(c.out, "pack");
  const RunControl control = checkpoint_control(c, scene);
  print_scene_notes(scene, c.method);
  std::vector<PackRun> runs;
  if (c.repeat == 1) {
    try {
      runs.push_back(pack_and_analyse(scene, c.method, c.threads, make_progress_bar(c.method), AnalysisOptions{}, control));
    } catch (const DemInterrupted& e) {
      std::cerr << "packbed: " << e.what() << " (" << control.checkpoints.path << ")\n"
                << "packbed: continue with: packbed resume " << c.out << "\n";
      return kExitInterrupted;
    }
  } else {
    runs = pack_seeds(scene, c.method, c.repeat, c.threads);
    runs.front().ensemble = ensemble_json(runs);
  }
  const PackRun& run = runs.front();
  print_analysis_warnings(run.analysis);
  print_summary(std::cout, run);
  if (!c.out.empty()) {
    // The first seed's files where a single pour puts them; the others under seed_S/.
    OutputDir dir(c.out, "pack");
    write_run_files(dir, "", run);
    for (std::size_t k = 1; k < runs.size(); ++k)
      write_run_files(dir, "seed_" + std::to_string(runs[k].scene.seed) + "/", runs[k]);
    dir.commit();
    if (!control.checkpoints.path.empty()) remove_checkpoint(c.out);
  } else if (!run.analysis_error.empty()) {
    std::cerr << "packbed: the packing is not kept: give --out DIR to keep it\n";
  }
  return report_run_errors(runs);
}

}  // namespace packbed
