#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "core/input_error.hpp"
#include "core/output_dir.hpp"
#include "tests/scratch_dir.hpp"

using namespace packbed;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path p = packbed::testing::scratch_dir("packbed_out") / name;
  fs::remove_all(p);
  return p;
}

int entries_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.exists();
  return n;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}
}  // namespace

TEST_CASE("OutputDir writes nothing visible until commit", "[unit]") {
  const fs::path parent = fresh_dir("commit"), dir = parent / "run";
  fs::create_directories(parent);
  {
    OutputDir out(dir.string(), "pack");
    CHECK_FALSE(fs::exists(dir));  // nothing on disk yet
    out.file("a.txt") << "alpha\n";
    out.file("sub/b.txt") << "beta\n";
    CHECK_FALSE(fs::exists(dir));  // still only the stage beside it
    out.commit();
  }
  CHECK(first_line(dir / "a.txt") == "alpha");
  CHECK(first_line(dir / "sub" / "b.txt") == "beta");
  CHECK(first_line(dir / kOutputMarker) == "pack");
  CHECK(entries_in(dir) == 3);     // a.txt, sub/, the marker
  CHECK(entries_in(parent) == 1);  // no stage left beside it
  fs::remove_all(parent);
}

TEST_CASE("OutputDir replaces an earlier output of the same command as a whole", "[unit]") {
  const fs::path parent = fresh_dir("replace"), dir = parent / "run";
  fs::create_directories(parent);
  {
    OutputDir out(dir.string(), "pack");
    out.file("old.txt") << "old\n";
    out.commit();
  }
  {
    OutputDir out(dir.string(), "pack");
    out.file("new.txt") << "new\n";
    out.commit();
  }
  CHECK_FALSE(fs::exists(dir / "old.txt"));  // nothing of the earlier run mixes with the new one
  CHECK(first_line(dir / "new.txt") == "new");
  CHECK(entries_in(parent) == 1);
  // Another command's output, or a directory packbed did not write, is refused before anything runs.
  CHECK_THROWS_AS(check_output_dir(dir.string(), "analyse"), InputError);
  fs::remove_all(parent);
}

TEST_CASE("OutputDir leaves nothing behind when the run fails", "[unit]") {
  const fs::path parent = fresh_dir("fail"), dir = parent / "run";
  fs::create_directories(parent);
  try {
    OutputDir out(dir.string(), "pack");
    out.file("particles.csv") << "x,y,z,r\n";
    throw std::runtime_error("packer failed");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(dir));
  CHECK(entries_in(parent) == 0);  // the stage went with it

  fs::create_directories(dir);  // an earlier output stays untouched when the new one fails
  std::ofstream(dir / kOutputMarker) << "pack\n";
  std::ofstream(dir / "old.txt") << "keep\n";
  { OutputDir(dir.string(), "pack").file("new.txt") << "x"; }
  CHECK(first_line(dir / "old.txt") == "keep");
  CHECK(entries_in(dir) == 2);
  CHECK(entries_in(parent) == 1);
  fs::remove_all(parent);
}

TEST_CASE("check_output_dir refuses files, paths below files and foreign directories", "[unit]") {
  const fs::path parent = fresh_dir("check");
  fs::create_directories(parent);
  std::ofstream(parent / "file") << "x\n";
  CHECK_THROWS_AS(check_output_dir((parent / "file").string(), "pack"), InputError);
  CHECK_THROWS_AS(check_output_dir((parent / "file" / "below").string(), "pack"), InputError);
  fs::create_directories(parent / "foreign");
  std::ofstream(parent / "foreign" / "notes.txt") << "mine\n";
  CHECK_THROWS_AS(check_output_dir((parent / "foreign").string(), "pack"), InputError);
  CHECK_THROWS_AS(check_output_dir("/proc/packbed_cannot_write_here", "pack"), InputError);
  CHECK_NOTHROW(check_output_dir((parent / "new" / "deeper").string(), "pack"));
  CHECK_FALSE(fs::exists(parent / "new"));  // checking writes nothing
  fs::create_directories(parent / "empty");
  CHECK_NOTHROW(check_output_dir((parent / "empty").string(), "pack"));
  fs::remove_all(parent);
}

TEST_CASE("A stage left by a killed run is removed by the next run beside it", "[unit]") {
  const fs::path parent = fresh_dir("stale"), dir = parent / "run";
  fs::create_directories(parent);
  // pid 2^22 + 1 is above Linux's pid_max limit, so no process has it.
  const fs::path stale = parent / ".run.stage-4194305";
  fs::create_directories(stale);
  std::ofstream(stale / "particles.csv") << "half\n";
  std::ofstream(parent / ".run.tmp4194305") << "half\n";
  {
    OutputDir out(dir.string(), "pack");
    out.file("a.txt") << "a\n";
    out.commit();
  }
  CHECK_FALSE(fs::exists(stale));
  CHECK_FALSE(fs::exists(parent / ".run.tmp4194305"));
  CHECK(entries_in(parent) == 1);
  fs::remove_all(parent);
}

TEST_CASE("write_file_atomically replaces a file whole and names it when it cannot", "[unit]") {
  const fs::path parent = fresh_dir("atomic");
  fs::create_directories(parent);
  write_file_atomically(parent / "r.json", "{}\n");
  write_file_atomically(parent / "r.json", "{\"a\": 1}\n");
  CHECK(first_line(parent / "r.json") == "{\"a\": 1}");
  CHECK(entries_in(parent) == 1);
  try {
    write_file_atomically(parent / "missing" / "r.json", "x");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("r.json") != std::string::npos);
  }
  fs::remove_all(parent);
}

TEST_CASE("SIGTERM while a stage is being written removes it", "[unit]") {
  const fs::path parent = fresh_dir("signal"), dir = parent / "run";
  fs::create_directories(parent);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // the child writes half an output, then is terminated
    install_stage_cleanup();
    OutputDir out(dir.string(), "pack");
    out.file("particles.csv") << "x,y,z,r\n";
    out.file("sub/report.json") << "{}\n";
    out.file("particles.csv").flush();
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(entries_in(parent) == 0);  // neither the output nor its stage
  fs::remove_all(parent);
}
