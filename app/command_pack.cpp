// `packbed --method NAME` (app/pack_run.cpp lists the methods): load scene → pack → analyse → write. No physics here.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/seed_runs.hpp"
#include "app/scene_options.hpp"
#include "core/output_dir.hpp"

namespace packbed {

int run_pack(const SceneOptions& options, const std::string& method, int threads, const std::string& out, int repeat) {
  check_repeat(repeat);
  const Scene scene = load_scene(options);
  if (!out.empty()) check_output_dir(out, "pack");
  print_scene_notes(scene, method);
  std::vector<PackRun> runs;
  if (repeat == 1) {
    runs.push_back(pack_and_analyse(scene, method, threads, make_progress_bar(method)));
  } else {
    runs = pack_seeds(scene, method, repeat, threads);
    runs.front().ensemble = ensemble_json(runs);
  }
  const PackRun& run = runs.front();
  print_analysis_warnings(run.analysis);
  print_summary(std::cout, run);
  if (!out.empty()) {
    // The first seed's files where a single pour puts them; the others under seed_S/.
    OutputDir dir(out, "pack");
    write_run_files(dir, "", run);
    for (std::size_t k = 1; k < runs.size(); ++k)
      write_run_files(dir, "seed_" + std::to_string(runs[k].scene.seed) + "/", runs[k]);
    dir.commit();
  } else if (!run.analysis_error.empty()) {
    std::cerr << "packbed: the packing is not kept: give --out DIR to keep it\n";
  }
  return report_run_errors(runs);
}

}  // namespace packbed
