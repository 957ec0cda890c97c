#pragma once
// The porosity-and-structure report of one packing in one scene: levelled bed, bulk porosity in
// control windows, per-cell table, radial profile, structure, correlations and permeability.
//
// Conventions (see also docs/design.md, "Porosity and structure"):
// - Level: the horizontal cross-section is covered by square columns 2 mean diameters wide (only
//   columns lying wholly inside the outer wall's face); a column's top is the highest sphere top
//   (z + r) among the spheres centred in it; the level is the lowest top over the non-empty columns,
//   i.e. the lowest point of the free surface at the scale of a couple of particles. Spheres centred
//   above the level are excluded.
// - Levelled bed: z from `floor_margin` = 3 mean diameters (the floor's layering has faded there) to
//   level - largest radius (no excluded sphere reaches below it). Windows, cells, profile and
//   structure all use this span.
// - Windows: `window_count` full-diameter cylinders `window_height` high, spread evenly so that the
//   first starts at the bottom of the bed span and the last ends at its top (one window: centred).
//   A bed too short for one window is an InputError on analysis.window_height.
// - Bulk: mean and sample standard deviation (n - 1) of the window porosities; with
//   exclude_inaccessible the cells no particle fits into are removed from every window.
// - Exact solid volume counts DEM overlaps twice unless options.subtract_overlaps (each pair lens is
//   removed from the window/cell holding the contact point); Monte Carlo counts them once.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "core/scene.hpp"
#include "geometry/region_cells.hpp"
#include "porosity/radial_profile.hpp"
#include "porosity/structure.hpp"
#include "porosity/wall_distance_profile.hpp"

namespace packbed {

// The bed span starts this many mean diameters above the floor (the floor's ordering is left out).
inline constexpr double floor_margin_diameters = 3.0;

struct AnalysisOptions {
  bool subtract_overlaps = false;
  // Porosity of the same container without inserts (e.g. from a run of that scene); when absent the
  // reference is the De Klerk correlation at D/d.
  std::optional<double> reference_porosity;
  bool structure = true;  // RDF, bond order, coordination
  // Monte Carlo points for the porosity against distance from the nearest wall (0 = skip).
  std::int64_t wall_distance_profile_points = 1'000'000;
  bool shell_profile = false;     // exact annular-shell profile beside the surface one (slower)
  bool window_profiles = false;   // surface profile of each control window as well
  bool laguerre = true;           // radical tessellation (with structure)
  int laguerre_clip_points = 400; // Monte Carlo points per clipped cell
};

struct PorosityWindow {
  double z_min = 0.0, z_max = 0.0;
  double porosity = 0.0;        // by the selected method
  double exact_porosity = 0.0;
  double solid_volume = 0.0;    // exact [m^3]
  double free_volume = 0.0;     // [m^3]
  std::optional<double> mc_porosity, mc_standard_error;
  std::int64_t mc_points = 0;
};

struct CellPorosity {
  RegionCell cell;
  double z_min = 0.0, z_max = 0.0;
  double porosity = 0.0;        // exact
  double solid_volume = 0.0, free_volume = 0.0;
  bool accessible = true;
  double gap = 0.0;             // D' [m]: diameter of the largest circle inscribed in the cell (the
                                // annulus width, or the innermost cylinder's diameter)
  double gap_over_d = 0.0;
  double jeschar = 0.0, sonntag = 0.0, de_klerk = 0.0;  // correlations at D'/d
  double permeability = 0.0;    // Kozeny–Carman with Mehta–Hawley at D', measured porosity [m^2]
};

struct StructureSummary {
  std::vector<porosity::RdfBin> rdf;
  double rdf_bin = 0.0, number_density = 0.0;
  std::int64_t references = 0;
  double q4_mean = 0.0, q6_mean = 0.0;
  double neighbour_cutoff = 1.2;     // times the sum of radii
  double crystal_fraction = 0.0;     // crystal-like particles (>= 7 solid bonds)
  bool ordered = false;              // crystal_fraction > ordered_threshold
  double ordered_threshold = 0.10;
  double contact_tolerance = 0.01;   // relative gap for a contact
  double mean_coordination = 0.0;
  std::vector<std::int64_t> coordination_histogram;  // index = number of contacts
  // Laguerre (radical) tessellation, see porosity/laguerre.hpp.
  bool laguerre = false;
  std::int64_t laguerre_cells = 0, laguerre_clipped = 0, laguerre_hidden = 0;
  double local_packing_fraction_mean = 0.0;           // all reference cells
  double local_packing_fraction_interior_mean = 0.0;  // unclipped cells only (exact volumes)
  double local_packing_fraction_bin = 0.02;
  std::vector<std::int64_t> local_packing_fraction_histogram;  // bins [k, k+1) * bin over [0, 1]
  double pore_diameter_mean = 0.0, pore_diameter_bin = 0.0;    // [m]
  std::vector<std::int64_t> pore_diameter_histogram;           // bins [k, k+1) * bin, last = [2d, inf)
};

struct AnalysisReport {
  std::string method;  // "exact" or "mc": which one feeds `porosity` of the windows and the bulk
  double level = 0.0, column_width = 0.0;
  double level_x = 0.0, level_y = 0.0;  // centre of the column that set the level [m]
  int columns = 0;
  double bed_z_min = 0.0, bed_z_max = 0.0, floor_margin = 0.0;
  std::int64_t spheres = 0, spheres_below_level = 0, spheres_in_bed = 0;
  double mean_diameter = 0.0, sauter_diameter = 0.0, min_radius = 0.0, max_radius = 0.0;
  double container_diameter = 0.0;

  double bulk_mean = 0.0, bulk_std = 0.0;
  double exact_bulk_mean = 0.0, exact_bulk_std = 0.0;
  std::optional<double> mc_bulk_mean, mc_bulk_std, mc_standard_error;  // error of the mean
  std::int64_t mc_points = 0;
  std::vector<PorosityWindow> windows;

  double overlap_volume_total = 0.0, overlap_volume_bed = 0.0, max_overlap = 0.0;
  bool overlaps_subtracted = false;

  std::vector<CellPorosity> cells;
  std::vector<std::string> excluded_cells;
  bool exclude_inaccessible = true;

  std::vector<porosity::ProfilePoint> profile;  // against distance from the outer wall (surface method)
  double profile_bin = 0.0;
  std::vector<porosity::ProfilePoint> shell_profile;  // exact annular shells, same bin (option)
  std::vector<std::vector<porosity::ProfilePoint>> window_profiles;  // surface method per window (option)
  std::vector<porosity::WallDistanceBin> wall_profile;  // against distance from the nearest wall (shell, MC)
  double wall_profile_bin = 0.0;

  std::optional<StructureSummary> structure;

  double D_over_d = 0.0, jeschar = 0.0, sonntag = 0.0, de_klerk = 0.0;

  double permeability = 0.0;            // free-area weighted over accessible cells [m^2]
  double reference_porosity = 0.0;      // container without inserts
  std::string reference_source;         // "given" or "de_klerk"
  double reference_permeability = 0.0;  // [m^2]
  double flow_gain = 0.0;               // sum k_i A_i / (k_ref A_container) - 1 at equal pressure drop
                                        // (JSON "flow_gain" with a given reference porosity, else
                                        // "flow_gain_vs_de_klerk_reference")
  double flow_gain_correlation = 0.0;   // the same with De Klerk porosities everywhere
};

AnalysisReport analyse(const Packing& packing, const Scene& scene);
AnalysisReport analyse(const Packing& packing, const Scene& scene, const AnalysisOptions& options);

// The "porosity", "structure", "correlations" and "permeability" objects of report.json.
nlohmann::json to_json(const AnalysisReport& report);

void write_profile_csv(std::ostream& out, const AnalysisReport& report);  // distance_m,porosity
void write_rdf_csv(std::ostream& out, const AnalysisReport& report);      // r_m,g
void write_shell_profile_csv(std::ostream& out, const AnalysisReport& report);  // distance_m,porosity
// distance_m,window_1,...,window_n (surface method per control window)
void write_window_profiles_csv(std::ostream& out, const AnalysisReport& report);
void write_wall_profile_csv(std::ostream& out, const AnalysisReport& report);  // distance_m,porosity,standard_error
std::string profile_svg(const AnalysisReport& report);
std::string rdf_svg(const AnalysisReport& report);

}  // namespace packbed
