#pragma once
// Resolution and validation of a scene, the part that needs neither geometry nor a packer: the
// container, sizes, materials, contact laws, inserts, plates, amount and analysis keys, defaults
// filled in (insert radii, plate angles, ...) and every value checked (finite, in range). The full
// resolution, which adds the cells and each packer's own plan, is resolve() in
// packers/resolve/scene_resolution.hpp. Throws InputError(key, reason) with the scene file's dotted key.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// At most this many particles: packers index spheres with 32-bit integers and a DEM sphere takes
// about 200 bytes, so 10^8 spheres already need about 20 GB, the memory of the largest machine the
// project runs on.
inline constexpr std::int64_t kMaxParticles = 100'000'000;

// The container at most this many smallest particle diameters wide and high: the packers' grids have
// cells about one diameter wide, so 10^4 diameters across is already 10^8 cells per layer.
inline constexpr double kMaxContainerDiameters = 1e4;

// Bounds that keep an analysis finite: windows (more overlap almost entirely), Monte Carlo points
// (10^9 take minutes).
inline constexpr int kMaxWindows = 1000;
inline constexpr std::int64_t kMaxMonteCarloPoints = 1'000'000'000;

// Radius of the outer wall's inside face (docs/design.md, "Container and walls"): with thick inserts
// (n > 0, thickness t) the outer wall is as thick as the tubes and centred on D/2, so its face is at
// D/2 - t/2 and every gap, the outermost included, is D/(2n+1) - t. Without inserts (or with
// volume-less ones) it is D/2.
double outer_face_radius(const Scene& scene);

// Centre-line radii of n equidistant volume-less tubes in a cylinder of diameter D: with
// D' = D/(2n+1), tube k (1..n, inside out) sits at (2k-1)D'/2.
std::vector<double> equidistant_radii(double container_diameter, int n);

// Gap between adjacent walls (and the innermost cylinder's diameter) for n tubes of thickness t.
double insert_gap(double container_diameter, int n, double thickness);

// Stage one of resolve(): everything that needs neither the cells nor a packer. Call resolve()
// (packers/resolve/scene_resolution.hpp) instead.
Scene resolve_values(Scene raw);

}  // namespace packbed
