#pragma once
// A scratch directory private to this test process (TMPDIR/<prefix>_<pid>), removed when the
// process ends, so test runs leave nothing behind.
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <unistd.h>

namespace packbed::testing {

inline std::filesystem::path scratch_dir(const std::string& prefix = "packbed_test") {
  struct Owned {
    std::map<std::string, std::filesystem::path> dirs;
    ~Owned() {
      std::error_code ignored;
      for (const auto& [prefix, dir] : dirs) std::filesystem::remove_all(dir, ignored);
    }
  };
  static Owned owned;
  auto [it, fresh] = owned.dirs.try_emplace(prefix);
  if (fresh) it->second = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(it->second);
  return it->second;
}

}  // namespace packbed::testing
