#pragma once
// The porosity-and-structure report of one packing in one scene, computed in stages a caller can pick
// (AnalysisOptions): packing faults, levelling and bed span, cells and windows, exact solid volumes,
// overlap correction, Monte Carlo, profiles, structure (with Laguerre), correlations and permeability.
//
// Conventions (see also docs/design.md, "Porosity and structure", and porosity/README.md):
// - Level: see porosity/bed_level.hpp. Cells that admit every particle size set the bed's level; the
//   others get their own, and those filled below the bed's top are "under-filled": their porosity is
//   taken over their own filled span and they are left out of the windows (named in `warnings`).
//   Spheres centred above the level are excluded.
// - Levelled bed: z from `floor_margin` = 3 mean diameters (the floor's layering has faded there) to
//   level - largest radius (no excluded sphere reaches below it). Windows, cells, profile and
//   structure all use this span.
// - Windows: `window_count` full-diameter cylinders `window_height` high, spread evenly so that the
//   first starts at the bottom of the bed span and the last ends at its top (one window: centred).
//   A bed too short for one window is an InputError on analysis.window_height.
// - Bulk: mean and sample standard deviation (n - 1) of the window porosities; with
//   exclude_inaccessible the cells no particle fits into are removed from every window.
// - Exact solid volume counts DEM overlaps twice unless options.subtract_overlaps (each pair lens is
//   removed from the window/cell holding the contact point); Monte Carlo counts them once. A porosity
//   that would fall outside [0, 1] (spheres sharing space) is reported as NaN (null) with a warning;
//   when the selected bulk value is one of them the analysis is an InputError on "packing".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "core/progress.hpp"
#include "core/scene.hpp"
#include "geometry/region_cells.hpp"
#include "porosity/packing_faults.hpp"
#include "porosity/radial_profile.hpp"
#include "porosity/structure_summary.hpp"

namespace packbed {

// The bed span starts this many mean diameters above the floor (the floor's ordering is left out).
inline constexpr double floor_margin_diameters = 3.0;

// Which stages run. Levelling, cells, windows, exact solids and correlations always do (they are
// cheap and every table needs them); the rest on request.
struct AnalysisOptions {
  bool subtract_overlaps = false;
  // Porosity of the same container without inserts (e.g. from a run of that scene); when absent the
  // reference is the De Klerk correlation at D/d.
  std::optional<double> reference_porosity;
  bool profile = true;            // surface profile against the distance from the outer wall
  bool shell_profile = false;     // exact annular-shell profile beside the surface one (slower)
  bool window_profiles = false;   // surface profile of each control window as well
  bool structure = true;          // RDF, bond order, coordination
  bool laguerre = true;           // radical tessellation (with structure)
  int laguerre_clip_points = 400; // Monte Carlo points per clipped cell
  Progress progress;              // stages done out of stages selected (optional)
};

// Only what the porosity tables of `sweep` and `calibrate` read: bulk, cells, permeability.
AnalysisOptions table_analysis();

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
  bool admits_all_sizes = true; // max_radius reaches the largest particle: fills like the bulk
  bool under_filled = false;    // filled below the bed's top: porosity over its own span, not in windows
  double level = 0.0;           // [m] the cell's own level (the bed level for bulk cells)
  double gap = 0.0;             // D' [m]: diameter of the largest circle inscribed in the cell (the
                                // annulus width, or the innermost cylinder's diameter)
  double gap_over_d = 0.0;
  double jeschar = 0.0, sonntag = 0.0, de_klerk = 0.0;  // correlations at D'/d
  double permeability = 0.0;    // Kozeny–Carman with Mehta–Hawley at D', measured porosity [m^2]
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
  std::vector<std::string> excluded_cells;      // left out of the windows: inaccessible or under-filled
  std::vector<std::string> under_filled_cells;
  bool exclude_inaccessible = true;

  porosity::PackingFaults faults;
  std::vector<std::string> warnings;  // what the numbers cannot be trusted for (faults, under-filled cells, ...)

  std::vector<porosity::ProfilePoint> profile;  // against distance from the outer wall (surface method)
  double profile_bin = 0.0;
  std::vector<porosity::ProfilePoint> shell_profile;  // exact annular shells, same bin (option)
  std::vector<std::vector<porosity::ProfilePoint>> window_profiles;  // surface method per window (option)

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

}  // namespace packbed
