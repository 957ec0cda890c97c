#pragma once
// The scene options every command shares (--scene/--preset and the overrides), and the one function
// that turns them into a resolved, checked scene.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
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
  bool dem_sleeping = false;  // --dem-sleeping: dem.sleeping = true
};

void add_scene_options(CLI::App& app, SceneOptions& options);

// --seed accepts the whole numbers a seed can hold and rejects the rest (a negative or too large seed
// would otherwise wrap round silently).
CLI::Validator seed_validator();

// --threads N: 0 (all cores) up to kMaxThreads, for every command that packs.
inline constexpr int kMaxThreads = 1024;
void add_threads_option(CLI::App& app, int& threads, const std::string& help);

// The overrides alone (--container-diameter ... --seed), for a command that sets the scene choice and
// the wall counts its own way (sweep).
void add_scene_overrides(CLI::App& app, SceneOptions& options);

// The help group of the overrides; overrides_json lists every option of that group.
inline constexpr const char* kOverridesGroup = "Scene overrides";

// The overrides given on `app`'s command line, one key per registered override (--wall-friction as
// "wall_friction", a number when the value is one, null when not given): what a saved sweep compares.
nlohmann::json overrides_json(const CLI::App& app);

// The raw scene: the preset or the file, then the command-line overrides (not yet resolved).
Scene scene_from_options(const SceneOptions& options);

// scene_from_options, resolve (packers/resolve/scene_resolution.hpp), then check_bed_fits_windows.
Scene load_scene(const SceneOptions& options);

// The bed expected from the scene plan must hold one analysis window above the floor margin, else
// InputError on analysis.window_height before anything is packed. A bed that holds one only when
// looser than kDensestPackingFraction gets a warning, before the pour, that its analysis may fail.
// Lives in app/ because the bed span is the porosity layer's rule.
void check_bed_fits_windows(Scene& resolved);

}  // namespace packbed
