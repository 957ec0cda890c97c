#include "core/material_library.hpp"

#include "core/input_error.hpp"
#include "core/joined.hpp"

namespace packbed {
namespace {

// Densities are typical values: the source gives none (see materials.csv notes).
const std::vector<MaterialSet>& library() {
  static const std::vector<MaterialSet> sets = {
      {{"glass", 1e8, 0.23, 2500.0}, {0.19, 0.93}},
      {{"polypropylene", 1e8, 0.42, 946.0}, {0.36, 0.66}},
  };
  return sets;
}

}  // namespace

std::optional<MaterialSet> find_material(const std::string& name) {
  for (const MaterialSet& s : library())
    if (s.material.name == name) return s;
  return std::nullopt;
}

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (const MaterialSet& s : library()) names.push_back(s.material.name);
  return names;
}

MaterialSet material_named(const std::string& name, const std::string& key) {
  const std::optional<MaterialSet> set = find_material(name);
  if (!set) throw InputError(key, "unknown material '" + name + "' (known: " + joined(material_names()) + ")");
  return *set;
}

}  // namespace packbed
