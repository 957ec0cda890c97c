#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "core/output_dir.hpp"

using namespace packbed;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("packbed_out_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}
}  // namespace

TEST_CASE("OutputDir writes nothing visible until commit", "[unit]") {
  const fs::path dir = fresh_dir("commit");
  {
    OutputDir out(dir.string());
    CHECK_FALSE(fs::exists(dir));  // nothing on disk yet
    out.file("a.txt") << "alpha\n";
    out.file("b.txt") << "beta\n";
    CHECK_FALSE(fs::exists(dir / "a.txt"));
    out.commit();
  }
  std::ifstream a(dir / "a.txt");
  std::string line;
  std::getline(a, line);
  CHECK(line == "alpha");
  CHECK(fs::exists(dir / "b.txt"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  CHECK(entries == 2);  // no temporaries left
  fs::remove_all(dir);
}

TEST_CASE("OutputDir leaves nothing behind when the run fails", "[unit]") {
  const fs::path dir = fresh_dir("fail");
  try {
    OutputDir out(dir.string());
    out.file("particles.csv") << "x,y,z,r\n";
    throw std::runtime_error("packer failed");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(dir));  // created by OutputDir, so removed again

  fs::create_directories(dir);  // an existing directory is kept, only our temporaries go
  std::ofstream(dir / "old.txt") << "keep\n";
  { OutputDir(dir.string()).file("new.txt") << "x"; }
  CHECK(fs::exists(dir / "old.txt"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  CHECK(entries == 1);
  fs::remove_all(dir);
}
