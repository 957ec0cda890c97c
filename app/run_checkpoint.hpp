#pragma once
// Where a checkpointed run keeps its state, and the command that resumes it. `packbed --method dem
// --out DIR` checkpoints into DIR/../.NAME.checkpoint/ (beside DIR, like the output stage):
//   command.json  the run's arguments, working directory and resolved scene (to resume it exactly)
//   dem.state     the pour (packers/dem/dem_packer.hpp, DemCheckpoints)
// The folder is removed once DIR is written; `packbed resume DIR` continues from it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

std::filesystem::path checkpoint_dir(const std::string& out);
std::string checkpoint_state_file(const std::string& out);

// The run as its checkpoint saved it.
struct SavedRun {
  std::vector<std::string> args;  // without the program name
  std::string cwd;
  nlohmann::json scene;           // core/scene_echo to_json of the resolved scene
};

// Creates the folder and writes command.json (replacing an earlier, unfinished run's checkpoint;
// returns whether there was one).
bool start_checkpoint(const std::string& out, const std::vector<std::string>& args, const Scene& scene);
// InputError on "resume" when DIR has no checkpoint or it cannot be read.
SavedRun read_saved_run(const std::string& out);
void remove_checkpoint(const std::string& out);

}  // namespace packbed
