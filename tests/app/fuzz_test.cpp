// Fuzz harness: the scene parser, the command line and the packing readers fed random and mutated
// inputs (the presets, the sample scenes, a packing packbed wrote, and degenerate packings), each case
// in the real binary under a time limit. Every case must end with exit 0 or 2, never a crash, a hang
// or a half-written output: after exit 0 the output directory is complete, after exit 2 it does not
// exist, and no stage is left beside it. Bounded loops with fixed seeds, so a failure reproduces.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include "run_packbed.hpp"

namespace fs = std::filesystem;
using packbed::testing::scratch_dir;
using packbed::testing::slurp;

namespace {

const std::string source_dir = PACKBED_SOURCE_DIR;
const std::string& small_b = packbed::testing::small_b_scene;
constexpr int kSecondsPerCase = 20;  // a case that takes longer counts as a hang

struct Outcome {
  int code = -1;  // exit code; 128 + n for a signal (137: killed by the time limit)
  std::string err;
};

// Runs packbed with `args` under the time limit.
Outcome run_limited(const std::string& args) {
  const fs::path err = scratch_dir() / "fuzz.err";
  const std::string command = "timeout -s KILL " + std::to_string(kSecondsPerCase) + " '" + PACKBED_BINARY + "' " +
                              args + " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.err = slurp(err);
  return o;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One case with an output directory: exit 0 or 2, and the directory complete or absent accordingly.
void check_case(const std::string& what, const std::string& args, const fs::path& out, const char* complete_file) {
  fs::remove_all(out);
  const Outcome o = run_limited(args + " --out " + quoted(out.string()));
  INFO(what << "\nargs: " << args << "\nexit " << o.code << "\n" << o.err);
  CHECK((o.code == 0 || o.code == 2));
  if (o.code == 0) {
    CHECK(fs::exists(out / complete_file));
    CHECK(fs::exists(out / ".packbed-output"));
  } else {
    CHECK_FALSE(fs::exists(out));
  }
  int stages = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    stages += e.path().filename().string().find(".stage-") != std::string::npos;
  CHECK(stages == 0);
}

const std::vector<std::string> hostile_values = {
    "-1",   "0",      "1e300", "-1e300", "inf", "nan",   "1e-300", "9223372036854775807", "-9223372036854775808",
    "99999999999999999999999", "1e12", "0.5", "3", "\"x\"", "[]", "{}", "true", "-0", "1e-9", "65"};

// A random mutation of a text: a number replaced by a hostile value, a line deleted, duplicated or
// swapped, the text cut short, garbage inserted, or a key misspelt.
std::string mutate(const std::string& text, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) lines.push_back("");
  std::string out;
  switch (pick(7)) {
    case 0: {  // a number replaced, several times over
      out = text;
      static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
      for (int k = 0, n = 1 + static_cast<int>(pick(3)); k < n; ++k) {
        std::vector<std::pair<std::size_t, std::size_t>> spans;
        for (std::sregex_iterator it(out.begin(), out.end(), number), end; it != end; ++it)
          spans.emplace_back(static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()));
        if (spans.empty()) break;
        const auto [at, length] = spans[pick(spans.size())];
        out.replace(at, length, hostile_values[pick(hostile_values.size())]);
      }
      return out;
    }
    case 1:
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())));
      break;
    case 2: {
      const std::size_t k = pick(lines.size());
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(k), lines[k]);
      break;
    }
    case 3:
      std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
      break;
    case 4:
      return text.substr(0, pick(text.size() + 1));
    case 5: {
      std::string garbage;
      for (std::size_t k = 0, n = 1 + pick(12); k < n; ++k) garbage += "=[]{}\",.#x1 \n\t-e"[pick(18)];
      std::string t = text;
      return t.insert(pick(t.size() + 1), garbage);
    }
    default: {
      std::string& line = lines[pick(lines.size())];
      line.insert(pick(line.size() + 1), 1, "qz_"[pick(3)]);
      break;
    }
  }
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace

TEST_CASE("fuzz: mutated scene files through check", "[regression]") {
  std::vector<std::string> scenes;
  for (const char* name : {"a", "b", "d", "e", "f", "g", "default"})
    scenes.push_back(slurp(source_dir + "/data/presets/" + name + ".toml"));
  scenes.push_back(slurp(small_b));
  scenes.push_back(slurp(source_dir + "/data/scenes/b_screen.toml"));
  std::mt19937 rng(11);
  const fs::path dir = scratch_dir() / "fuzz_scenes";
  fs::create_directories(dir);
  for (int n = 0; n < 90; ++n) {
    std::string text = scenes[static_cast<std::size_t>(n) % scenes.size()];
    for (int k = 0, rounds = 1 + n % 3; k < rounds; ++k) text = mutate(text, rng);
    const fs::path file = dir / ("case" + std::to_string(n) + ".toml");
    write(file, text);
    check_case("scene case " + std::to_string(n) + ":\n" + text, "check --scene " + quoted(file.string()),
               dir / "out", "scene.toml");
  }
}

TEST_CASE("fuzz: random command lines through check", "[regression]") {
  const std::vector<std::string> options = {"--preset", "--inserts", "--plates", "--particles", "--particle-diameter",
                                            "--container-diameter", "--fill-height", "--seed", "--material",
                                            "--friction", "--wall-friction", "--wall-thickness", "--scene"};
  const std::vector<std::string> values = {"a", "g", "default", "glass", "nylon", "0", "1", "-1", "16", "40",
                                           "0.003", "1e30", "inf", "nan", "1e-12", "0.0001", "99999999999999999999",
                                           "9223372036854775807", "", "--json", "/dev/null", "0..7"};
  std::mt19937 rng(12);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const fs::path dir = scratch_dir() / "fuzz_cli";
  fs::create_directories(dir);
  for (int n = 0; n < 60; ++n) {
    std::string args = "check";
    for (std::size_t k = 0, m = 1 + pick(5); k < m; ++k)
      args += " " + options[pick(options.size())] + " " + quoted(values[pick(values.size())]);
    check_case("command line case " + std::to_string(n), args, dir / "out", "scene.toml");
  }
}

TEST_CASE("fuzz: mutated and degenerate packings through analyse", "[regression]") {
  const fs::path dir = scratch_dir() / "fuzz_packings";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = "--scene " + quoted(small_b);
  const Outcome base = run_limited("--method drop " + scene + " --out " + quoted((dir / "base").string()));
  REQUIRE(base.code == 0);
  const std::string csv = slurp(dir / "base" / "particles.csv"), dump = slurp(dir / "base" / "particles.dump");

  // Degenerate packings: one sphere, duplicate centres, centres on a line and on a plane, heavy overlaps.
  std::vector<std::pair<std::string, std::string>> cases;
  auto rows = [](int n, auto&& row) {
    std::string text = "x,y,z,r\n";
    for (int i = 0; i < n; ++i) text += row(i) + "\n";
    return text;
  };
  auto num = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  cases.push_back({"single sphere", rows(1, [](int) { return std::string("0,0,0.0015,0.0015"); })});
  cases.push_back({"duplicate centres", rows(200, [](int) { return std::string("0.003,0,0.02,0.0015"); })});
  cases.push_back({"centres on a line", rows(200, [&](int i) { return "0,0," + num(0.0015 + 1e-4 * i) + ",0.0015"; })});
  cases.push_back({"centres on a plane", rows(200, [&](int i) {
                     return num(-0.012 + 0.0012 * (i % 20)) + "," + num(-0.012 + 0.0024 * (i / 20)) + ",0.0015,0.0015";
                   })});
  cases.push_back({"heavy overlaps", rows(400, [&](int i) {
                     return num(0.004 * std::cos(i)) + "," + num(0.004 * std::sin(i)) + "," + num(0.0015 + 2e-4 * i) + ",0.0015";
                   })});
  cases.push_back({"empty file", ""});
  std::mt19937 rng(13);
  for (int n = 0; n < 24; ++n) {
    const bool as_dump = n % 2 == 1;
    std::string text = as_dump ? dump : csv;
    for (int k = 0, rounds = 1 + n % 2; k < rounds; ++k) text = mutate(text, rng);
    cases.push_back({(as_dump ? "mutated dump " : "mutated csv ") + std::to_string(n), text});
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const bool as_dump = cases[k].second.rfind("ITEM:", 0) == 0;
    const fs::path file = dir / ("case" + std::to_string(k) + (as_dump ? ".dump" : ".csv"));
    write(file, cases[k].second);
    check_case(cases[k].first, "analyse " + quoted(file.string()) + " " + scene, dir / "out", "report.json");
  }
}

TEST_CASE("fuzz: mutated small scenes packed end to end", "[regression]") {
  const std::string text = slurp(small_b);
  std::mt19937 rng(14);
  const fs::path dir = scratch_dir() / "fuzz_pack";
  fs::create_directories(dir);
  for (int n = 0; n < 8; ++n) {
    const std::string mutated = mutate(text, rng);
    const fs::path file = dir / ("case" + std::to_string(n) + ".toml");
    write(file, mutated);
    check_case("pack case " + std::to_string(n) + ":\n" + mutated, "--method drop --scene " + quoted(file.string()),
               dir / "out", "particles.csv");
  }
}
