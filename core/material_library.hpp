#pragma once
// The named material sets of the paper (data/reference/materials.csv): elastic constants for
// particles and walls plus the contact friction and restitution calibrated with them.
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

struct MaterialSet {
  Material material;
  ContactLaw contact;
};

// nullopt for an unknown name.
std::optional<MaterialSet> find_material(const std::string& name);
std::vector<std::string> material_names();

// find_material, or InputError(key, "unknown material ... (known: ...)") for an unknown name.
MaterialSet material_named(const std::string& name, const std::string& key);

}  // namespace packbed
