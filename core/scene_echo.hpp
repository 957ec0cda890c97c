#pragma once
// The scene echoed back: as a TOML scene file (re-loadable: load -> echo -> load gives the same scene,
// lengths in metres, every value written) and as JSON for reports.
#include <nlohmann/json.hpp>
#include <string>

#include "core/scene.hpp"

namespace packbed {

// Assumptions and warnings are written as comments: they are what resolution concluded, not input.
std::string to_toml(const Scene& scene);
nlohmann::json to_json(const Scene& scene);

// Shortest decimal text that reads back as exactly `v` (always with a '.' or exponent).
std::string format_double(double v);

}  // namespace packbed
