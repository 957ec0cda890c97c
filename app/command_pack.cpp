// `packbed --method NAME` (app/pack_run.cpp lists the methods): load scene → pack → analyse → write. No physics here.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "app/scene_options.hpp"
#include "core/output_dir.hpp"

namespace packbed {

int run_pack(const SceneOptions& options, const std::string& method, int threads,
             const std::string& out) {
  const Scene scene = load_scene(options);
  if (!out.empty()) check_output_dir(out, "pack");
  print_scene_notes(scene, method);
  const PackRun run = pack_and_analyse(scene, method, threads, make_progress_bar(method));
  print_analysis_warnings(run.analysis);
  print_summary(std::cout, run);
  if (!out.empty()) {
    OutputDir dir(out, "pack");
    write_run_files(dir, "", run);
    dir.commit();
  } else if (!run.analysis_error.empty()) {
    std::cerr << "packbed: the packing is not kept: give --out DIR to keep it\n";
  }
  return report_run_errors(run);
}

}  // namespace packbed
