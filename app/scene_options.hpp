#pragma once
// The scene options every command shares (--scene/--preset and the overrides), and the one function
// that turns them into a resolved, checked scene.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "core/scene.hpp"

namespace packbed {

struct SceneOptions {
  std::string scene_file;  // --scene FILE
  std::string preset;      // --preset NAME; neither: "default"
  std::optional<int> inserts, plates;
  std::optional<double> container_diameter, particle_diameter, fill_height, friction, wall_friction,
      wall_thickness;
  std::optional<std::int64_t> particles;
  std::optional<std::string> material;
  std::optional<std::uint64_t> seed;
};

void add_scene_options(CLI::App& app, SceneOptions& options);

// The overrides alone (--container-diameter ... --seed), for a command that sets the scene choice and
// the wall counts its own way (sweep).
void add_scene_overrides(CLI::App& app, SceneOptions& options);

// The raw scene: the preset or the file, then the command-line overrides (not yet resolved).
Scene scene_from_options(const SceneOptions& options);

// scene_from_options, resolve, then the cell-accessibility check (check_cells).
Scene load_scene(const SceneOptions& options);

// Every particle class must fit into some region cell (else InputError on particles.sizes); cells no
// particle fits into are named in scene.warnings. Lives in app/ because it needs the geometry layer.
void check_cells(Scene& resolved);

}  // namespace packbed
