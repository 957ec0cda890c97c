#pragma once
// Scene files (TOML). Schema, lengths in metres unless the file says `units = "mm"` at the top:
//   name, seed, units
//   [container]  diameter, height
//   [inserts]    count, thickness, height, radii (optional; default equidistant)
//   [plates]     count, thickness, inner_radius, height, angles (optional, radians; default 2 pi k/m)
//   [particles]  basis = "mass"|"number", sizes = [{diameter, fraction}, ...] or diameter = d,
//                count | mass | fill_height, assumed_porosity
//   [materials.particle], [materials.wall]  material = "glass"|"polypropylene" (sets the values),
//                name, youngs_modulus, poisson_ratio, density
//   [contact.particle_particle], [contact.particle_wall]  friction, restitution
//   [dem], [drop], [analysis]  the fields of DemParameters, DropParameters, AnalysisParameters
//                (drop.release_height of older files is accepted and has no effect; resolve warns)
// The result is raw (unresolved): pass it to resolve(). Every error is an InputError naming the key.
#include <string>
#include <string_view>

#include "core/scene.hpp"

namespace packbed {

Scene parse_scene_toml(std::string_view text, const std::string& source_name);
Scene load_scene_file(const std::string& path);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace packbed
