// `packbed export liggghts [scene options] --out DIR`: the same scene as a LIGGGHTS 3.8 input deck
// (in.packbed + STL meshes), for large beds on a cluster; `packbed analyse DIR/packing.dump` reads
// the result back.
#include <filesystem>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/commands.hpp"
#include "core/input_error.hpp"
#include "core/output_dir.hpp"
#include "core/size_distribution.hpp"
#include "packers/dem/liggghts_deck.hpp"

namespace packbed {
namespace fs = std::filesystem;

void add_export_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string format, out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "write the scene as an input deck for another code");
  cmd->add_option("format", options->format, "target code: liggghts")
      ->required()
      ->check(CLI::IsMember({"liggghts"}));
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--out", options->out, "directory for the deck (new, empty, or an earlier export)")->required();
  cmd->callback([options] {
    const Scene scene = load_scene(options->scene);
    const fs::path out(options->out);
    check_output_dir(options->out, "export");
    OutputDir dir(options->out, "export");
    write_liggghts_deck(scene, draw_radii(scene), dir.directory(""));
    dir.commit();
    std::cout << "LIGGGHTS 3.8 deck written to " << (out / "in.packbed").string() << "\n"
              << "run: cd " << out.string() << " && mpirun -np 2 liggghts -in in.packbed\n"
              << "then: packbed analyse " << (out / "packing.dump").string()
              << " <same scene options> --out DIR\n";
  });
}

}  // namespace packbed
