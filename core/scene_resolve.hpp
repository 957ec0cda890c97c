#pragma once
// Resolution and validation of a scene, the part that needs no geometry: every default filled in,
// derived values (insert radii, plate angles, time step, ...) computed, every value checked (finite,
// in range). The full resolution, which also needs the cells, is resolve() in geometry/scene_plan.hpp.
// Throws InputError(key, reason) with the scene file's dotted key.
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

// Bounds that keep a run finite: analysis windows (more overlap almost entirely), Monte Carlo points
// (10^9 take minutes), DEM time steps (10^9 steps of a small bed take days).
inline constexpr int kMaxWindows = 1000;
inline constexpr std::int64_t kMaxMonteCarloPoints = 1'000'000'000;
inline constexpr double kMaxDemSteps = 1e9;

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

// Rayleigh time of a sphere of radius R: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2(1+nu)).
double rayleigh_time(const Material& material, double radius);

// A material as dem models it: Young's modulus times dem.stiffness_scale. The DEM packer's contact
// laws, its time step and the LIGGGHTS deck all take their materials through it.
Material dem_material(const Material& material, const DemParameters& dem);

// The DEM time step: dem.dt when set, else dem.rayleigh_fraction x the Rayleigh time of the
// smallest sphere (radius r_min) of dem_material(particle). Resolve, the DEM packer and the LIGGGHTS
// deck all take it here.
double dem_time_step(const DemParameters& dem, const Material& particle, double r_min);
// Steps longer than this fraction of the Rayleigh time under-resolve a contact (a warning).
constexpr double kMaxRayleighFraction = 0.2;

// The checks of the values the DEM packer reads (dem.*, both contact laws; each finite and in range),
// InputError with the key: resolve runs them, and so does the DEM packer on the scene it is given (a
// library caller may have edited a resolved scene), one rule for both.
void check_dem_parameters(const Scene& scene);

// The rain slab's own rule, for a slab placed by resolve or given by the scene: dem.insertion_z_min
// below dem.insertion_z_max, and that inside the container. InputError with the key. resolve() runs
// it on the scene's slab, and the pours (packers/pour insertion_slab) on the scene they are given.
void check_insertion_slab(const Scene& scene);

// Stage one of resolve(): everything except the particle count from a fill height (and the default
// count), the DEM rain slab and the cell checks. Call resolve() (geometry/scene_plan.hpp) instead.
Scene resolve_values(Scene raw);

}  // namespace packbed
