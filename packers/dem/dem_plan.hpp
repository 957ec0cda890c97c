#pragma once
// What dem derives from a scene, owned here once: its materials (softened by dem.stiffness_scale),
// the Rayleigh time, the time step, the neighbour-list skin, the checks of its keys and the notes it
// makes. resolve() (packers/resolve/scene_resolution.hpp) runs resolve_dem on every scene, so `check`,
// the scene echo and the report read the time step and skin it fills in; the packer and the LIGGGHTS
// deck derive from the same functions.
#include "core/scene.hpp"

namespace packbed {

// At most this many time steps (dem.max_time / dem.dt): 10^9 steps of a small bed take days.
inline constexpr double kMaxDemSteps = 1e9;

// Steps longer than this fraction of the Rayleigh time under-resolve a contact (a warning).
constexpr double kMaxRayleighFraction = 0.2;

// Rayleigh time of a sphere of radius R: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2(1+nu)).
double rayleigh_time(const Material& material, double radius);

// A material as dem models it: Young's modulus times dem.stiffness_scale. The DEM packer's contact
// laws, its time step and the LIGGGHTS deck all take their materials through it.
Material dem_material(const Material& material, const DemParameters& dem);

// The DEM time step: dem.dt when set, else dem.rayleigh_fraction x the Rayleigh time of the
// smallest sphere (radius r_min) of dem_material(particle).
double dem_time_step(const DemParameters& dem, const Material& particle, double r_min);

// The checks of the values the DEM packer reads (dem.*, both contact laws; each finite and in range),
// InputError with the key: resolve_dem runs them, and so does the DEM packer on the scene it is given
// (a library caller may have edited a resolved scene), one rule for both.
void check_dem_parameters(const Scene& scene);

// The skin a run needs: positive, as resolve_dem sets it (InputError on dem.skin for a scene that was
// not resolved). The packer and the LIGGGHTS deck both check it.
void check_resolved_skin(const Scene& scene);

// dem's part of resolution: the checks above, dem.dt from the Rayleigh time when not given, the skin
// (0.25 x the smallest diameter when not given), and dem's notes (the time step assumed, a step above
// kMaxRayleighFraction of the Rayleigh time, the shortcuts in use). The rain slab, which needs the
// expected bed, is the pours' (packers/pour/rain_slab.hpp).
void resolve_dem(Scene& scene);

}  // namespace packbed
