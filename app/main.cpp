// packbed: packed beds of spheres in cylinders with inserts. Parse -> load scene -> run -> write.
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "core/output_dir.hpp"

int main(int argc, char** argv) {
  packbed::install_stage_cleanup();
  return packbed::run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}
