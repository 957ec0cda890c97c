#pragma once
// The paper's systems a–g as scenes (docs/design.md, "Scene model"), plus "default" (system b,
// 3 inserts).
// A preset is unresolved but complete: pass it through resolve() before use.
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// Defaults: 3 inserts for a-e and g, 8 plates for f and g (the paper used 0-7 inserts, 4/8/16 plates;
// other counts are allowed). inserts / plates override the defaults where the system has that kind of
// wall; giving one to a system without it, or an unknown name, is an InputError. 40,000 spheres.
Scene preset_scene(const std::string& name, std::optional<int> inserts = std::nullopt,
                   std::optional<int> plates = std::nullopt);

std::vector<std::string> preset_names();

// The paper's polydisperse distribution: mass fractions 10/20/40/20/10 % of 2.5–3.5 mm.
SizeDistribution paper_polydisperse();

}  // namespace packbed
