// `packbed --method dem --out DIR` checkpoints; stopped by SIGTERM or killed, `packbed resume DIR`
// ends with the same particles.csv, byte for byte, as the run never stopped.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/app/run_packbed.hpp"

using namespace packbed::testing;
namespace fs = std::filesystem;

namespace {

// A softer tiny scene (larger time step): the pour takes a few seconds of wall time.
std::string soft_scene() { return tiny_scene_file("resume_scene", "[materials.particle]\nyoungs_modulus = 1e7\n"); }

// Starts the dem run in the background, waits for its first checkpoint, sends `signal`, and returns
// the run's exit code.
int stop_after_first_checkpoint(const std::string& scene, const fs::path& out, const std::string& signal) {
  const fs::path state = out.parent_path() / ("." + out.filename().string() + ".checkpoint") / "dem.state";
  const fs::path code = out.parent_path() / (out.filename().string() + ".code");
  const std::string script = "'" + std::string(PACKBED_BINARY) + "' --method dem --scene '" + scene + "' --threads 2 --out '" +
                             out.string() + "' --checkpoint-every 0.2 >/dev/null 2>&1 & pid=$!; "
                             "for i in $(seq 600); do [ -f '" + state.string() + "' ] && break; sleep 0.05; done; "
                             "kill -" + signal + " $pid; wait $pid; echo $? > '" + code.string() + "'";
  REQUIRE(std::system(script.c_str()) == 0);
  return std::stoi(slurp(code));
}

// A fresh folder scratch/NAME holding the unbroken run of `scene` in NAME/plain, the bytes a resumed
// run must end with.
fs::path folder_with_plain_run(const std::string& scene, const std::string& name, int threads) {
  const fs::path dir = scratch_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const BinaryRun plain = run_packbed("--method dem --scene '" + scene + "' --threads " + std::to_string(threads) +
                                      " --out '" + (dir / "plain").string() + "'");
  REQUIRE(plain.code == 0);
  return dir;
}

}  // namespace

TEST_CASE("A dem run stopped by SIGTERM resumes to the same particles, byte for byte", "[integration]") {
  const std::string scene = soft_scene();
  const fs::path dir = folder_with_plain_run(scene, "resume_term", 1);

  const fs::path out = dir / "stopped";
  CHECK(stop_after_first_checkpoint(scene, out, "TERM") == 6);
  CHECK_FALSE(fs::exists(out));  // nothing half-written
  REQUIRE(fs::exists(dir / ".stopped.checkpoint" / "command.json"));

  const BinaryRun resumed = run_packbed("resume '" + out.string() + "' --threads 1");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(slurp(out / "particles.csv") == slurp(dir / "plain" / "particles.csv"));
  CHECK(slurp(out / "report.json").find("\"resumes\": 1") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / ".stopped.checkpoint"));  // removed once the output is in place
}

TEST_CASE("A dem run killed after a periodic checkpoint resumes to the same particles", "[integration]") {
  const std::string scene = soft_scene();
  const fs::path dir = folder_with_plain_run(scene, "resume_kill", 2);
  const fs::path out = dir / "killed";
  CHECK(stop_after_first_checkpoint(scene, out, "KILL") != 0);
  const BinaryRun resumed = run_packbed("resume '" + out.string() + "'");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(slurp(out / "particles.csv") == slurp(dir / "plain" / "particles.csv"));
}

TEST_CASE("A dem run killed before its first checkpoint is poured again by resume", "[integration]") {
  const std::string scene = soft_scene();
  const fs::path dir = folder_with_plain_run(scene, "resume_early", 1);
  const fs::path out = dir / "early", command = dir / ".early.checkpoint" / "command.json";
  const std::string script = "'" + std::string(PACKBED_BINARY) + "' --method dem --scene '" + scene + "' --out '" +
                             out.string() + "' >/dev/null 2>&1 & pid=$!; for i in $(seq 600); do [ -f '" +
                             command.string() + "' ] && break; sleep 0.01; done; kill -KILL $pid; wait $pid; true";
  REQUIRE(std::system(script.c_str()) == 0);
  REQUIRE(fs::exists(command));
  const BinaryRun resumed = run_packbed("resume '" + out.string() + "'");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(resumed.err.find("before its first checkpoint") != std::string::npos);
  CHECK(slurp(out / "particles.csv") == slurp(dir / "plain" / "particles.csv"));
}

TEST_CASE("Checkpoint and resume refuse what they cannot do, naming the key", "[integration]") {
  const std::string scene = soft_scene();
  const fs::path dir = scratch_dir() / "resume_refused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "x").string();
  BinaryRun r = run_packbed("--method drop --scene '" + scene + "' --out '" + out + "' --checkpoint-every 10");
  CHECK(r.code == 2);
  CHECK(r.err.find("--checkpoint-every") != std::string::npos);
  r = run_packbed("--method dem --scene '" + scene + "' --checkpoint-every 10");
  CHECK(r.code == 2);
  CHECK(r.err.find("needs --out") != std::string::npos);
  r = run_packbed("resume '" + out + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("resume: no checkpoint") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  // A scene file edited after the checkpoint: resuming would mix two scenes.
  const fs::path edited = dir / "edited";
  CHECK(stop_after_first_checkpoint(scene, edited, "TERM") == 6);
  std::ofstream(scene, std::ios::app) << "[contact.particle_particle]\nfriction = 0.3\n";
  r = run_packbed("resume '" + edited.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("no longer the one checkpointed") != std::string::npos);
  CHECK_FALSE(fs::exists(edited));
}
