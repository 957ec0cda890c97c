// `packbed --method drop|dem`: load scene → pack → analyse → write. No physics here.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/scene_options.hpp"

namespace packbed {

int run_pack(const SceneOptions& options, const std::string& method, int threads,
             const std::string& out) {
  const Scene scene = load_scene(options);
  print_scene_notes(scene, method);
  const PackRun run = pack_and_analyse(scene, method, threads, make_progress_bar(method));
  print_analysis_warnings(run.analysis);
  print_summary(std::cout, run);
  if (!out.empty()) write_run(out, run);
  return 0;
}

}  // namespace packbed
