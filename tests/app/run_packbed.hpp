#pragma once
// Runs the real packbed binary (PACKBED_BINARY) with captured stdout/stderr, for end-to-end tests.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/scratch_dir.hpp"

namespace packbed::testing {

struct BinaryRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// data/scenes/small_b.toml: the small system-b scene most end-to-end tests pack.
inline const std::string small_b_scene = std::string(PACKBED_SOURCE_DIR) + "/data/scenes/small_b.toml";

// A 700-sphere monodisperse scene in a 25 mm cylinder, written to the scratch folder as NAME.toml:
// small enough for end-to-end runs of about a second. `extra` is appended (more TOML tables).
inline std::string tiny_scene_file(const std::string& name, const std::string& extra = "") {
  const std::filesystem::path p = scratch_dir() / (name + ".toml");
  std::ofstream(p) << "name = \"tiny\"\nseed = 5\n[container]\ndiameter = 0.025\nheight = 0.06\n"
                      "[particles]\nbasis = \"number\"\nsizes = [ { diameter = 0.003, fraction = 1.0 } ]\n"
                      "count = 700\n[analysis]\nwindow_height = 0.004\nwindow_count = 2\nmc_points = 20000\n"
                   << extra;
  return p.string();
}

inline std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// One CSV row split into its fields, quotes removed ("" inside quotes is one quote).
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string f;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') f += c, ++i;
      else if (c == '"') quoted = false;
      else f += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(f);
      f.clear();
    } else {
      f += c;
    }
  }
  fields.push_back(f);
  return fields;
}

inline BinaryRun run_packbed(const std::string& args) {
  const auto out = scratch_dir() / "stdout.txt", err = scratch_dir() / "stderr.txt";
  const std::string command = std::string("'") + PACKBED_BINARY + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  BinaryRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace packbed::testing
