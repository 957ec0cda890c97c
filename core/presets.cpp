#include "core/presets.hpp"

#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/material_library.hpp"

namespace packbed {

SizeDistribution paper_polydisperse() {
  SizeDistribution s;
  s.basis = SizeDistribution::Basis::mass;
  s.classes = {{2.5e-3, 0.1}, {2.75e-3, 0.2}, {3.0e-3, 0.4}, {3.25e-3, 0.2}, {3.5e-3, 0.1}};
  return s;
}

std::vector<std::string> preset_names() { return {"a", "b", "c", "d", "e", "f", "g", "default"}; }

Scene preset_scene(const std::string& name, std::optional<int> inserts, std::optional<int> plates) {
  const std::string sys = name == "default" ? "b" : name;
  if (sys.size() != 1 || sys[0] < 'a' || sys[0] > 'g') {
    throw InputError("--preset", "unknown preset '" + name + "' (valid: " + joined(preset_names()) + ")");
  }
  const char c = sys[0];
  const bool has_inserts = c != 'f', has_plates = c == 'f' || c == 'g';
  if (inserts && !has_inserts) throw InputError("--inserts", "preset " + name + " has no concentric inserts");
  if (plates && !has_plates) throw InputError("--plates", "preset " + name + " has no radial plates");

  Scene s;
  s.name = name;
  s.container.diameter = 0.120;
  s.container.height = 0.150;
  const MaterialSet glass = *find_material("glass");
  s.particle_material = s.wall_material = glass.material;
  s.particle_particle = s.particle_wall = glass.contact;
  if (c == 'c') s.particle_wall.friction = 0.9;  // the paper raised only the wall friction
  if (c == 'a' || c == 'd')
    s.sizes = SizeDistribution{SizeDistribution::Basis::number, {{3.0e-3, 1.0}}};
  else
    s.sizes = paper_polydisperse();
  s.amount.count = 40000;

  if (has_inserts) s.inserts.count = inserts.value_or(c == 'f' ? 0 : 3);
  if (c == 'd' || c == 'e') s.inserts.thickness = 1e-3;
  if (has_plates) s.plates.count = plates.value_or(8);
  if (s.inserts.count < 0) throw InputError("--inserts", "must not be negative");
  if (s.plates.count < 0) throw InputError("--plates", "must not be negative");
  // Name the variant when the defaults were overridden, so reports say which scene they are.
  std::string variant;
  if (inserts) variant += std::to_string(*inserts) + " inserts";
  if (plates) variant += (variant.empty() ? "" : ", ") + std::to_string(*plates) + " plates";
  if (!variant.empty()) s.name += " (" + variant + ")";
  return s;
}

}  // namespace packbed
