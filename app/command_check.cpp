// `packbed check`: load, resolve and validate a scene, echo it fully resolved.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {

void add_check_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    bool json = false;
    std::string out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* check = app.add_subcommand("check", "validate a scene and print it fully resolved (TOML)");
  add_scene_options(*check, options->scene);
  check->add_flag("--json", options->json, "print JSON instead of TOML");
  check->add_option("--out", options->out, "also write scene.toml and scene.json into this directory");
  check->callback([options] {
    const Scene scene = load_scene(options->scene);
    for (const std::string& a : scene.assumptions) std::cerr << "packbed: assumed: " << a << "\n";
    for (const std::string& w : scene.warnings) std::cerr << "packbed: warning: " << w << "\n";
    if (options->json)
      std::cout << to_json(scene).dump(2) << "\n";
    else
      std::cout << to_toml(scene);
    if (!options->out.empty()) {
      OutputDir dir(options->out);
      dir.file("scene.toml") << to_toml(scene);
      dir.file("scene.json") << to_json(scene).dump(2) << "\n";
      dir.commit();
    }
  });
}

}  // namespace packbed
