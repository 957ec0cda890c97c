#pragma once
// Output directories written all-or-nothing. Every file of a command goes into a stage directory beside
// the target (DIR/../.NAME.stage-PID), and commit() puts the whole stage in place with one rename (an
// atomic exchange when a previous output is replaced). Without commit (an error on the way) the
// destructor removes the stage; SIGINT and SIGTERM remove it too (install_stage_cleanup), and a stage
// left by a killed run is removed by the next run writing beside it.
//
// A directory may be replaced only when it is empty or holds a previous output of the same command
// (marked by the file .packbed-output naming the command); check_output_dir says so before any work.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace packbed {

// Throws InputError on "--out" unless `path` can take an output of `command` ("pack", "analyse", ...):
// not an existing file, not below a file, in a place this process can create directories in, and
// either absent, empty or holding a previous output of the same command. Writes nothing.
void check_output_dir(const std::string& path, const std::string& command);

// The name of the marker file and what it holds: the command that wrote the directory.
inline constexpr const char* kOutputMarker = ".packbed-output";

class OutputDir {
 public:
  // Touches nothing on disk until the first file() or directory(); check_output_dir runs here too.
  OutputDir(std::string path, std::string command);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The stream for `name` ("report.json", or one level down: "drop/report.json"); the same stream on
  // repeated calls.
  std::ostream& file(const std::string& name);
  // A subdirectory of the stage, created, for writers that fill a whole directory themselves; with an
  // empty name the stage itself.
  std::string directory(const std::string& name);
  // Flush and check every file (a failed write throws std::runtime_error naming the file, the stage is
  // removed), then put the stage in place.
  void commit();

  const std::string& path() const { return path_; }

 private:
  void open_stage();
  struct Entry {
    std::string name;
    std::unique_ptr<std::ofstream> stream;
  };
  std::string path_, command_, stage_;
  bool committed_ = false;
  std::vector<Entry> entries_;
};

// One file written all-or-nothing (a temporary beside it, renamed into place): for outputs that grow
// file by file, such as a sweep's records. Throws std::runtime_error naming the file on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Removes stage directories and temporaries (.NAME.stage-PID, .NAME.tmpPID) in `dir` whose process is
// gone: what a killed run left behind.
void remove_stale_stages(const std::filesystem::path& dir);

// SIGINT and SIGTERM remove every stage under way, then end the process as the signal would (unless a
// StopDeferral lives: core/stop_request.hpp); a write
// beyond the file size limit fails with an error instead of killing the process. Called once by main.
void install_stage_cleanup();

}  // namespace packbed
