// `packbed check`: load, resolve and validate a scene, echo it fully resolved with its plan.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {

void add_check_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    bool json = false;
    std::string out, method;  // method: only the notes that concern it (default: every note)
  };
  auto options = std::make_shared<Options>();
  CLI::App* check = app.add_subcommand("check", "validate a scene and print it fully resolved (TOML)");
  add_scene_options(*check, options->scene);
  check->add_flag("--json", options->json, "print JSON instead of TOML");
  check->add_option("--out", options->out, "also write scene.toml and scene.json into this directory");
  check->add_option("--method", options->method,
                    "print only the assumptions and warnings that concern this packer (default: all of them)")
      ->check(CLI::IsMember(packing_method_names()));
  check->callback([options] {
    const Scene scene = load_scene(options->scene);
    if (!options->out.empty()) check_output_dir(options->out, "check");
    print_plan(std::cerr, scene);
    if (options->method.empty()) {
      for (const Note& a : scene.assumptions) std::cerr << "packbed: assumed: " << a.text << "\n";
      for (const Note& w : scene.warnings) std::cerr << "packbed: warning: " << w.text << "\n";
    } else {
      print_scene_notes(scene, options->method);
    }
    if (options->json) {
      nlohmann::json j = to_json(scene);
      j["plan"] = plan_json(scene);  // what the geometry makes of it (expected bed, free area, cells)
      std::cout << j.dump(2) << "\n";
    }
    else
      std::cout << to_toml(scene);
    if (!options->out.empty()) {
      OutputDir dir(options->out, "check");
      dir.file("scene.toml") << to_toml(scene);
      dir.file("scene.json") << to_json(scene).dump(2) << "\n";
      dir.commit();
    }
  });
}

}  // namespace packbed
