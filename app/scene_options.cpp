#include "app/scene_options.hpp"

#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/material_library.hpp"
#include "core/presets.hpp"
#include "core/scene_file.hpp"
#include "core/scene_resolve.hpp"
#include "core/size_distribution.hpp"
#include "geometry/region_cells.hpp"

namespace packbed {

void add_scene_options(CLI::App& app, SceneOptions& o) {
  auto* scene = app.add_option("--scene", o.scene_file, "scene file (TOML)");
  auto* preset = app.add_option("--preset", o.preset, "built-in scene: a..g (the paper's systems) or default");
  scene->excludes(preset);
  preset->excludes(scene);
  app.add_option("--inserts", o.inserts, "number of concentric inserts");
  app.add_option("--plates", o.plates, "number of radial plates");
  add_scene_overrides(app, o);
}

void add_scene_overrides(CLI::App& app, SceneOptions& o) {
  app.add_option("--container-diameter", o.container_diameter, "container inner diameter [m]");
  app.add_option("--particle-diameter", o.particle_diameter, "monodisperse particles of this diameter [m]");
  app.add_option("--particles", o.particles, "number of particles");
  app.add_option("--fill-height", o.fill_height, "fill the bed to this height [m]");
  app.add_option("--material", o.material, "material of particles and walls: glass or polypropylene");
  app.add_option("--friction", o.friction, "particle-particle friction coefficient (e.g. from calibrate)");
  app.add_option("--wall-friction", o.wall_friction, "particle-wall friction coefficient");
  app.add_option("--wall-thickness", o.wall_thickness, "thickness of inserts and plates [m]");
  app.add_option("--seed", o.seed, "random seed");
}

namespace {

// Radii/angles that merely restate the equidistant defaults are dropped, so overriding the diameter or
// count of an echoed scene re-derives them instead of keeping stale positions.
bool is_equidistant(const std::vector<double>& radii, double diameter) {
  const std::vector<double> expected = equidistant_radii(diameter, static_cast<int>(radii.size()));
  for (std::size_t k = 0; k < radii.size(); ++k)
    if (std::abs(radii[k] - expected[k]) > 1e-12 * diameter) return false;
  return true;
}

}  // namespace

Scene scene_from_options(const SceneOptions& o) {
  Scene s;
  if (!o.scene_file.empty()) {
    s = load_scene_file(o.scene_file);
    if (o.inserts) {
      s.inserts.count = *o.inserts;
      s.inserts.radii.clear();
    }
    if (o.plates) {
      s.plates.count = *o.plates;
      s.plates.angles.clear();
    }
  } else {
    s = preset_scene(o.preset.empty() ? "default" : o.preset, o.inserts, o.plates);
  }
  if (o.container_diameter) {
    if (is_equidistant(s.inserts.radii, s.container.diameter)) s.inserts.radii.clear();
    s.container.diameter = *o.container_diameter;
  }
  if (o.particle_diameter) s.sizes = SizeDistribution{SizeDistribution::Basis::number, {{*o.particle_diameter, 1.0}}};
  // A count and a fill height together: at most that many particles, stopping at the fill height.
  if (o.particles || o.fill_height) {
    s.amount.mass.reset();
    s.amount.count = o.particles;
    s.amount.fill_height = o.fill_height;
  }
  if (o.material) {
    const MaterialSet set = material_named(*o.material, "--material");
    s.particle_material = s.wall_material = set.material;
    s.particle_particle = s.particle_wall = set.contact;
  }
  if (o.friction) s.particle_particle.friction = *o.friction;
  if (o.wall_friction) s.particle_wall.friction = *o.wall_friction;
  if (o.wall_thickness) s.inserts.thickness = s.plates.thickness = *o.wall_thickness;
  if (o.seed) s.seed = *o.seed;
  return s;
}

void check_cells(Scene& s) {
  const std::vector<RegionCell> cells = region_cells(s);
  const RegionCell* widest = nullptr;
  for (const RegionCell& c : cells)
    if (!widest || c.max_radius > widest->max_radius) widest = &c;
  const double d_max = max_diameter(s.sizes), d_min = min_diameter(s.sizes);
  if (widest && d_max / 2 > widest->max_radius) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "a particle of diameter %.6g m fits into no cell: the widest cell ('%s') admits diameters "
                  "up to %.6g m",
                  d_max, widest->name.c_str(), 2 * widest->max_radius);
    throw InputError("particles.sizes", buf);
  }
  const std::vector<std::string> empty = inaccessible_cells(cells, d_min / 2);
  if (!empty.empty()) {
    s.warnings.push_back(std::to_string(empty.size()) + " of " + std::to_string(cells.size()) +
                         " cells admit no particle and stay empty: " + joined(empty));
  }
}

Scene load_scene(const SceneOptions& options) {
  Scene s = resolve(scene_from_options(options));
  check_cells(s);
  return s;
}

}  // namespace packbed
