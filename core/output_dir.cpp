#include "core/output_dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/stop_request.hpp"

namespace packbed {

namespace fs = std::filesystem;

namespace {

// The stages under way, for the signal handler: fixed slots, so the handler allocates nothing.
constexpr int kSlots = 8;
char stage_paths[kSlots][4096];
std::atomic<bool> stage_used[kSlots];   // slot claimed
std::atomic<bool> stage_ready[kSlots];  // path written: the handler may use it

int register_stage(const std::string& path) {
  if (path.size() >= sizeof stage_paths[0]) return -1;
  for (int k = 0; k < kSlots; ++k) {
    bool expected = false;
    if (stage_used[k].compare_exchange_strong(expected, true)) {
      std::memcpy(stage_paths[k], path.c_str(), path.size() + 1);
      stage_ready[k] = true;
      return k;
    }
  }
  return -1;  // more stages at once than slots: a signal then leaves this one for the next run
}

void unregister_stage(int slot) {
  if (slot < 0) return;
  stage_ready[slot] = false;
  stage_used[slot] = false;
}

// Removes a stage from the signal handler with plain system calls (a stage is at most two levels deep).
void remove_tree(const char* path, int depth) {
  if (depth < 3) {
    if (DIR* dir = ::opendir(path)) {
      while (const dirent* e = ::readdir(dir)) {
        if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0) continue;
        char child[4096];
        const int n = std::snprintf(child, sizeof child, "%s/%s", path, e->d_name);
        if (n <= 0 || n >= static_cast<int>(sizeof child)) continue;
        if (::unlink(child) != 0) remove_tree(child, depth + 1);
      }
      ::closedir(dir);
    }
  }
  ::rmdir(path);
}

extern "C" void on_terminating_signal(int sig) {
  if (stop_deferred()) {  // a loop that saves its state ends the run itself
    request_stop();
    return;
  }
  for (int k = 0; k < kSlots; ++k)
    if (stage_ready[k]) remove_tree(stage_paths[k], 0);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// `path` made absolute without a trailing separator, so parent_path() is the directory holding it.
fs::path normalised(const std::string& path) {
  fs::path p = fs::absolute(path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

std::string read_marker(const fs::path& dir) {
  std::ifstream in(dir / kOutputMarker);
  std::string command;
  std::getline(in, command);
  return command;
}

// Whether this process can create a directory in `dir` (what the stage needs): tried, then undone.
void probe_writable(const fs::path& dir, const std::string& path) {
  const fs::path probe = dir / (".packbed-probe-" + std::to_string(::getpid()));
  if (::mkdir(probe.c_str(), 0700) != 0)
    throw InputError("--out", "cannot write '" + path + "': " + std::strerror(errno) + " in '" + dir.string() + "'");
  ::rmdir(probe.c_str());
}

std::string write_error(const fs::path& file, int error) {
  return file.string() + ": write failed" + (error != 0 ? std::string(": ") + std::strerror(error) : std::string());
}

}  // namespace

void check_output_dir(const std::string& path, const std::string& command) {
  if (path.empty()) throw InputError("--out", "is empty");
  const fs::path p = normalised(path);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw InputError("--out", "'" + path + "' exists and is not a directory");
    if (!fs::is_empty(p, ec) && read_marker(p) != command)
      throw InputError("--out", "'" + path + "' is not empty and holds no earlier output of `packbed " + command +
                                    "`; choose a new or empty directory");
    probe_writable(p.parent_path(), path);  // the stage goes beside it
    return;
  }
  fs::path existing = p.parent_path();
  while (!existing.empty() && !fs::exists(fs::symlink_status(existing, ec)) && existing != existing.root_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw InputError("--out", "'" + existing.string() + "' is not a directory, so '" + path + "' cannot be created");
  probe_writable(existing, path);
}

OutputDir::OutputDir(std::string path, std::string command) : path_(std::move(path)), command_(std::move(command)) {
  check_output_dir(path_, command_);
}

OutputDir::~OutputDir() {
  if (committed_ || stage_.empty()) return;
  std::error_code ec;
  entries_.clear();
  fs::remove_all(stage_, ec);
  for (int k = 0; k < kSlots; ++k)
    if (stage_ready[k] && stage_ == stage_paths[k]) unregister_stage(k);
}

void OutputDir::open_stage() {
  if (!stage_.empty()) return;
  if (committed_) throw std::logic_error("OutputDir: a file after commit");
  const fs::path target = normalised(path_);
  fs::create_directories(target.parent_path());
  remove_stale_stages(target.parent_path());
  const fs::path stage = target.parent_path() / ("." + target.filename().string() + ".stage-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(stage, ec);
  fs::create_directory(stage);
  stage_ = stage.string();
  register_stage(stage_);
}

std::string OutputDir::directory(const std::string& name) {
  if (name.empty()) {
    open_stage();
    return stage_;
  }
  if (name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument("OutputDir::directory: '" + name + "' is not a plain directory name");
  open_stage();
  const fs::path dir = fs::path(stage_) / name;
  fs::create_directories(dir);
  return dir.string();
}

std::ostream& OutputDir::file(const std::string& name) {
  for (Entry& e : entries_)
    if (e.name == name) return *e.stream;
  const std::size_t slash = name.find('/');
  const std::string leaf = slash == std::string::npos ? name : name.substr(slash + 1);
  if (leaf.empty() || leaf.find('/') != std::string::npos || leaf == "." || leaf == ".." || name.front() == '/')
    throw std::invalid_argument("OutputDir::file: '" + name + "' is not a file name (at most one directory deep)");
  if (slash != std::string::npos) directory(name.substr(0, slash));
  open_stage();
  Entry e;
  e.name = name;
  e.stream = std::make_unique<std::ofstream>(fs::path(stage_) / name, std::ios::binary);
  if (!*e.stream) throw std::runtime_error((fs::path(path_) / name).string() + ": cannot create file");
  e.stream->precision(17);
  entries_.push_back(std::move(e));
  return *entries_.back().stream;
}

void OutputDir::commit() {
  open_stage();  // an output with no files is still an (empty) output
  for (Entry& e : entries_) {
    errno = 0;
    e.stream->close();
    if (e.stream->fail()) throw std::runtime_error(write_error(fs::path(path_) / e.name, errno));
  }
  {
    std::ofstream marker(fs::path(stage_) / kOutputMarker);
    marker << command_ << '\n';
    errno = 0;
    marker.close();
    if (marker.fail()) throw std::runtime_error(write_error(fs::path(path_) / kOutputMarker, errno));
  }
  const fs::path target = normalised(path_);
  std::error_code ec;
  if (!fs::exists(target, ec)) {
    fs::rename(stage_, target);
  } else if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(stage_, ec);  // the stage's name now holds the previous output
  } else {
    // A file system without the exchange: the previous output moves aside first.
    const fs::path old = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
    fs::rename(target, old);
    fs::rename(stage_, target);
    fs::remove_all(old, ec);
  }
  committed_ = true;
  for (int k = 0; k < kSlots; ++k)
    if (stage_ready[k] && stage_ == stage_paths[k]) unregister_stage(k);
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  const int slot = register_stage(temporary.string());
  std::ofstream out(temporary, std::ios::binary);
  if (!out) {
    unregister_stage(slot);
    throw std::runtime_error(path.string() + ": cannot create file: " + std::strerror(errno));
  }
  out << content;
  errno = 0;
  out.close();
  const int error = errno;
  std::error_code ec;
  if (out.fail()) {
    fs::remove(temporary, ec);
    unregister_stage(slot);
    throw std::runtime_error(write_error(path, error));
  }
  fs::rename(temporary, path, ec);
  unregister_stage(slot);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot rename into place");
  }
}

void remove_stale_stages(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.') continue;
    std::size_t at = name.rfind(".stage-");
    std::size_t digits = at == std::string::npos ? 0 : at + 7;
    if (at == std::string::npos) {
      at = name.rfind(".tmp");
      if (at == std::string::npos) continue;
      digits = at + 4;
    }
    if (digits >= name.size() || name.find_first_not_of("0123456789", digits) != std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + digits, nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    fs::remove_all(it->path(), ec);
  }
}

void install_stage_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_terminating_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::signal(SIGXFSZ, SIG_IGN);  // past the file size limit a write fails (EFBIG) and is reported
}

}  // namespace packbed
