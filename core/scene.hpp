#pragma once
// The scene: plain data describing one packed-bed design, SI units throughout.
// A Scene handed to a packer or to the porosity layer is always resolved (every default filled in,
// derived values such as insert radii computed) and valid: see resolve() in
// packers/resolve/scene_resolution.hpp.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace packbed {

// z-axis cylinder, floor at z = 0.
struct Container {
  double diameter = 0.120;  // inner diameter D [m]
  double height = 0.150;    // H [m]
};

// n equidistant concentric tubes. Volume-less (thickness 0): gap D' = D/(2n+1), tube k (1..n, inside
// out) at radius (2k-1)D'/2. Thick: walls centred on those radii, every gap D/(2n+1) - t.
struct ConcentricInserts {
  int count = 0;
  double thickness = 0.0;  // t [m]; 0 = volume-less, both faces active
  double height = 0.0;     // [m]; resolved: 0 in a file means the full container height
  std::vector<double> radii;  // resolved: centre-line radius of each tube, inside out
};

// m radial plates at equal angles, plate k at angle 2*pi*k/m from +x.
struct RadialPlates {
  int count = 0;
  double thickness = 0.0;     // [m]; 0 = volume-less
  double inner_radius = 0.0;  // [m]; plates run from here to the outer wall
  double height = 0.0;        // [m]; resolved: 0 in a file means the full container height
  std::vector<double> angles;  // resolved: angle of each plate [rad]
};

struct SizeClass {
  double diameter = 0.0;  // [m]
  double fraction = 0.0;  // mass or number fraction, see SizeDistribution::basis
};

struct SizeDistribution {
  enum class Basis { mass, number };
  Basis basis = Basis::mass;
  std::vector<SizeClass> classes;  // one class = monodisperse
};

// How many particles: exactly one of these is set in a resolved scene; `count` is always resolved.
struct ParticleAmount {
  std::optional<std::int64_t> count;
  std::optional<double> mass;         // total mass [kg]
  std::optional<double> fill_height;  // bed height [m], converted with `assumed_porosity`
  // Used only to turn a fill height into a count: a lower bound on bed porosity, so the count is an
  // upper bound and the packers stop at the fill height (reported in Scene::assumptions).
  double assumed_porosity = 0.30;
};

struct Material {
  std::string name = "glass";
  double youngs_modulus = 1e8;  // Y [Pa]
  double poisson_ratio = 0.23;
  double density = 2500.0;      // [kg/m^3]
};

struct ContactLaw {
  double friction = 0.19;     // Coulomb mu
  double restitution = 0.93;  // e
};

struct DemParameters {
  double dt = 0.0;                 // [s]; 0 = derive from rayleigh_fraction
  double rayleigh_fraction = 0.15; // dt = fraction * Rayleigh time when dt == 0
  enum class Pouring { rain, cloud };  // steady rain from a fixed height, or all at once
  Pouring pouring = Pouring::rain;
  double insertion_rate = 1e5;     // [particles/s] for rain
  double insertion_z_min = 0.0;    // [m]; 0 = resolved from the expected bed height
  double insertion_z_max = 0.0;    // [m]
  double initial_velocity = 0.0;   // [m/s] downward speed at insertion
  double settle_kinetic_energy = 1e-9;  // [J] per particle
  double settle_max_velocity = 0.01;    // [m/s]
  double settle_hold_time = 0.01;       // [s] both must hold this long
  double max_time = 3.0;                // [s] physical time limit
  double skin = 0.0;                    // [m]; 0 = 0.25 * smallest diameter (set by resolve)
  double gravity = 9.81;                // [m/s^2]
  // A shortcut: the Young's moduli of particles and walls times this in dem (and its LIGGGHTS deck),
  // softer contacts and a time step longer by 1/sqrt(scale); 1 = the materials as given.
  double stiffness_scale = 1.0;
  // A shortcut: the bed also counts as settled once no sphere has moved more than this fraction of
  // the smallest diameter in dem.settle_hold_time (its structure, hence its porosity, is fixed while
  // the last vibrations die away); 0 = only the kinetic-energy rule.
  double settle_displacement_fraction = 0.0;
  // A shortcut: spheres that stay slower than sleep_speed for sleep_time are frozen until a touching
  // sphere moves faster than wake_speed or one of their contacts opens (packers/dem/stepper.hpp).
  // 0 = resolved: 0.1 x settle_max_velocity, settle_hold_time, settle_max_velocity.
  bool sleeping = false;
  double sleep_speed = 0.0;  // [m/s]
  double sleep_time = 0.0;   // [s]
  double wake_speed = 0.0;   // [m/s]
};

struct DropParameters {
  double tolerance = 2e-9;         // relative to the radius
  int max_events_per_sphere = 2000;
  int max_redrops = 20;
  // A scene file set drop.release_height. Accepted so that older files still load, with no effect:
  // a sphere's fall starts just above whatever it can meet, and without inertia the starting height
  // does not change the packing (resolve warns).
  bool release_height_given = false;
};

// The rigid pour (packers/rigid): hard spheres, contacts as impulses. It pours exactly as [dem]
// describes (pouring, insertion slab and rate, initial velocity, gravity); these are its numerical
// settings. 0 = chosen by the packer from the scene, and reported as assumed.
struct RigidParameters {
  // [s] a fixed step; 0 = adaptive steps: step_fraction x r_min over the speed that all but a
  // thousandth of the awake spheres keep below, from the step at the largest fall speed up to twice that
  double dt = 0.0;
  // Default step: on a 5,000-sphere pour (60 mm, one tube) 0.1 gave porosity 0.4078 +- 0.0004 (s.e.,
  // 4 seeds), 0.3 0.4085 and 0.5 0.4086 (2 seeds each) in a third and a fifth of the steps, but at
  // 0.2 and above small pours in narrow cells no longer settle within max_time and friction matters
  // less (tests/rigid); see bench/README.md "rigid".
  double step_fraction = 0.5;    // largest distance a sphere moves in a step, over the smallest radius
  int max_sweeps = 10;           // Gauss-Seidel sweeps per step, at most, in a shallow awake bed
  // A step whose deepest cluster of awake load-bearing spheres (joined by contacts that carry load)
  // spans L mean diameters of height gets up to sweeps_per_layer x L sweeps when that is more than
  // max_sweeps (0: max_sweeps whatever the depth).
  double sweeps_per_layer = 1.0;
  double sweep_tolerance = 1e-2; // sweeps stop when no impulse changes by more than this x m g dt
  bool sleeping = true;          // spheres at rest become obstacles until touched
  double sleep_speed = 0.0;      // [m/s]; 0 = 0.01 x sqrt(g d_min)
  double sleep_time = 0.0;       // [s]; 0 = sqrt(d_max / g)
  double wake_speed = 0.0;       // [m/s]; 0 = 10 x sleep_speed
  double max_time = 3.0;         // [s] physical time limit
  // Spheres awake for more than ten sleep times (rattlers, rollers) do not hold up the end of the
  // pour while they are no more than this fraction of the bed (at least one).
  double settle_awake_fraction = 0.01;
};

struct AnalysisParameters {
  enum class PorosityMethod { exact, mc };
  PorosityMethod porosity_method = PorosityMethod::exact;
  double window_height = 0.030;  // [m] control-cylinder height
  int window_count = 5;
  std::int64_t mc_points = 10'000'000;
  double profile_bin = 0.0;      // [m]; 0 = d/40 with d the mean diameter
  bool exclude_inaccessible = true;  // drop cells no particle fits into from the bulk figure
};

// A note of resolution: what it assumed that the user did not say, or a warning, and the packing
// methods it concerns (empty: every run; the DEM time step concerns dem alone, the insertion slab dem
// and rigid, which pour alike).
struct Note {
  std::string text;
  std::vector<std::string> methods;
  Note(std::string note_text, std::vector<std::string> for_methods = {})
      : text(std::move(note_text)), methods(std::move(for_methods)) {}
  bool operator==(const Note& o) const { return text == o.text && methods == o.methods; }
};

// The texts of notes, in order.
inline std::vector<std::string> note_texts(const std::vector<Note>& notes) {
  std::vector<std::string> texts;
  for (const Note& n : notes) texts.push_back(n.text);
  return texts;
}

struct Scene {
  std::string name = "default";
  Container container;
  ConcentricInserts inserts;
  RadialPlates plates;
  SizeDistribution sizes;
  ParticleAmount amount;
  Material particle_material;
  Material wall_material;
  ContactLaw particle_particle;
  ContactLaw particle_wall;
  DemParameters dem;
  DropParameters drop;
  RigidParameters rigid;
  AnalysisParameters analysis;
  std::uint64_t seed = 1;
  std::vector<Note> assumptions;  // what resolution assumed that the user did not say
  std::vector<Note> warnings;     // valid but suspicious (cells no particle fits into, large dt)
};

}  // namespace packbed
