#include "app/scene_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/input_error.hpp"
#include "core/material_library.hpp"
#include "core/presets.hpp"
#include "core/scene_resolve.hpp"
#include "core/scene_file.hpp"
#include "core/size_distribution.hpp"
#include "geometry/scene_plan.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "porosity/analysis.hpp"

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
  app.add_option("--container-diameter", o.container_diameter, "container inner diameter [m]")->group(kOverridesGroup);
  app.add_option("--particle-diameter", o.particle_diameter, "monodisperse particles of this diameter [m]")->group(kOverridesGroup);
  app.add_option("--particles", o.particles, "number of particles")->group(kOverridesGroup);
  app.add_option("--fill-height", o.fill_height, "fill the bed to this height [m]")->group(kOverridesGroup);
  app.add_option("--material", o.material, "material of particles and walls: glass or polypropylene")->group(kOverridesGroup);
  app.add_option("--friction", o.friction, "particle-particle friction coefficient (e.g. from calibrate)")->group(kOverridesGroup);
  app.add_option("--wall-friction", o.wall_friction, "particle-wall friction coefficient")->group(kOverridesGroup);
  app.add_option("--wall-thickness", o.wall_thickness, "thickness of inserts and plates [m]")->group(kOverridesGroup);
  app.add_option("--seed", o.seed, "random seed (0 .. 18446744073709551615)")->check(seed_validator())->group(kOverridesGroup);
  app.add_flag("--dem-sleeping", o.dem_sleeping,
               "dem: freeze spheres at rest until something touches them (a shortcut, dem.sleeping; about half the time)")
      ->group(kOverridesGroup);
}

nlohmann::json overrides_json(const CLI::App& app) {
  nlohmann::json j = nlohmann::json::object();
  for (const CLI::Option* opt : app.get_options([](const CLI::Option* o) { return o->get_group() == kOverridesGroup; })) {
    std::string key = opt->get_name(false, true);
    key.erase(0, key.find_first_not_of('-'));
    std::replace(key.begin(), key.end(), '-', '_');
    if (opt->count() == 0) {
      j[key] = nullptr;
      continue;
    }
    if (opt->get_type_size() == 0) {  // a flag
      j[key] = true;
      continue;
    }
    // As the number it names when it is one, so a record keeps comparing equal however it was typed.
    const std::string text = opt->results().back();
    std::size_t used = 0;
    try {
      if (text.find_first_of(".eE") == std::string::npos && text.find_first_not_of("-0123456789") == std::string::npos) {
        if (text[0] == '-') j[key] = std::stoll(text, &used);
        else j[key] = std::stoull(text, &used);
      } else {
        const double v = std::stod(text, &used);
        j[key] = v;
      }
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size()) j[key] = text;
  }
  return j;
}

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const std::string max = std::to_string(std::numeric_limits<std::uint64_t>::max());
        const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
        const std::string trimmed = digits ? v.substr(std::min(v.find_first_not_of('0'), v.size() - 1)) : v;
        if (!digits || trimmed.size() > max.size() || (trimmed.size() == max.size() && trimmed > max))
          return "the seed must be a whole number from 0 to " + max + " (got " + v + ")";
        return "";
      },
      "SEED");
}

void add_threads_option(CLI::App& app, int& threads, const std::string& help) {
  app.add_option("--threads", threads, help)->check(CLI::Range(0, kMaxThreads));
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
  if (o.dem_sleeping) s.dem.sleeping = true;
  return s;
}

void check_bed_fits_windows(Scene& s) {
  const ScenePlan plan = plan_scene(s);
  const double floor_margin = floor_margin_diameters * mean_diameter(s.sizes);
  const double top_off = max_diameter(s.sizes) / 2;  // the span ends a largest radius below the top
  auto mm = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g mm", v * 1e3);
    return std::string(buf);
  };
  auto bed_text = [&](double height, double fraction) {
    char f[16];
    std::snprintf(f, sizeof f, "%g", fraction);
    const bool at_fill_height = s.amount.fill_height && *s.amount.fill_height == height;
    return at_fill_height ? "the fill height " + mm(height)
                          : std::to_string(*s.amount.count) + " particles make a bed about " + mm(height) +
                                " high (at packing fraction " + f + ")";
  };
  const double top = plan.expected_bed_height - top_off, span = top - floor_margin;
  if (span < s.analysis.window_height) {
    const std::string extent =
        span > 0 ? ": the span analysed (3 mean diameters above the floor to the top minus the largest radius) is z = " +
                       mm(floor_margin) + " .. " + mm(top) + ", " + mm(span) + " high"
                 : ", which leaves nothing above the floor margin z = " + mm(floor_margin) +
                       " (3 mean diameters) once the largest radius is taken off the top";
    throw InputError("analysis.window_height", bed_text(plan.expected_bed_height, kExpectedPackingFraction) + extent +
                                                   ", less than one " + mm(s.analysis.window_height) +
                                                   " window; use more particles or a smaller analysis.window_height");
  }
  const double dense = expected_bed_height(s, plan.free_area, kDensestPackingFraction);
  const double dense_span = dense - top_off - floor_margin;
  if (dense_span < s.analysis.window_height)
    s.warnings.push_back(std::string("analysis.window_height: ") + bed_text(dense, kDensestPackingFraction) +
                         ", which spans " + mm(std::max(dense_span, 0.0)) + " above the floor margin, less than one " +
                         mm(s.analysis.window_height) +
                         " window; a dense pour may be too short to analyse (its packing is kept: packbed analyse "
                         "it with a scene of smaller analysis.window_height)");
}

Scene load_scene(const SceneOptions& options) {
  Scene s = resolve(scene_from_options(options));
  check_bed_fits_windows(s);
  return s;
}

}  // namespace packbed
