#pragma once
// The paper's systems a–g as scenes (DESIGN.md "Scene model"), plus "default" (system b, 3 inserts).
// A preset is unresolved but complete: pass it through resolve() before use.
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// inserts / plates override the preset's defaults where the system has them; giving one to a system
// without that kind of wall, or an unknown name, is an InputError.
Scene preset_scene(const std::string& name, std::optional<int> inserts = std::nullopt,
                   std::optional<int> plates = std::nullopt);

std::vector<std::string> preset_names();

// The paper's polydisperse distribution: mass fractions 10/20/40/20/10 % of 2.5–3.5 mm.
SizeDistribution paper_polydisperse();

}  // namespace packbed
