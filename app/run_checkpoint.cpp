#include "app/run_checkpoint.hpp"

#include <fstream>
#include <system_error>

#include "core/input_error.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormat = "packbed checkpoint v1";

}  // namespace

fs::path checkpoint_dir(const std::string& out) {
  fs::path target = fs::absolute(out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  return target.parent_path() / ("." + target.filename().string() + ".checkpoint");
}

std::string checkpoint_state_file(const std::string& out) { return (checkpoint_dir(out) / "dem.state").string(); }

bool start_checkpoint(const std::string& out, const std::vector<std::string>& args, const Scene& scene) {
  const fs::path dir = checkpoint_dir(out);
  std::error_code ec;
  const bool replaced = fs::exists(dir, ec);
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the checkpoint folder " + dir.string() + ": " + ec.message());
  const nlohmann::json command = {
      {"format", kFormat}, {"args", args}, {"cwd", fs::current_path().string()}, {"scene", to_json(scene)}};
  write_file_atomically(dir / "command.json", command.dump(2) + "\n");
  return replaced;
}

SavedRun read_saved_run(const std::string& out) {
  const fs::path file = checkpoint_dir(out) / "command.json";
  std::ifstream in(file);
  if (!in)
    throw InputError("resume", "no checkpoint of '" + out + "' (looked for " + file.string() +
                                   "; only dem runs with --out checkpoint)");
  nlohmann::json command;
  try {
    command = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("resume", file.string() + " is not a checkpoint: " + e.what());
  }
  if (command.value("format", "") != kFormat || !command.contains("args") || !command.contains("scene"))
    throw InputError("resume", file.string() + " is not a " + std::string(kFormat) + " file");
  return {command["args"].get<std::vector<std::string>>(), command.value("cwd", ""), command["scene"]};
}

void remove_checkpoint(const std::string& out) {
  std::error_code ec;
  fs::remove_all(checkpoint_dir(out), ec);
}

}  // namespace packbed
