#pragma once
// The results of a sweep: designs ranked by porosity, gains over the design without inserts, the
// correlations at D'/d, and (when both methods ran) how well the fast method ranks like the reference.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep_record.hpp"
#include "porosity/wall_correlation_fit.hpp"

namespace packbed {

struct SweepRow {
  SweepRecord record;
  int rank = 0;  // 1 = most porous among this method's packed designs; 0 for failed designs
  // Against the design with 0 inserts, the same plates and the same method (when the grid holds it):
  std::optional<double> porosity_gain;      // porosity - base porosity
  std::optional<double> permeability_gain;  // permeability / base permeability - 1
  // With seed ensembles (sweep --repeat): the gain's standard error, and whether this design's mean
  // is within noise of the next-ranked design of its method (porosity/sample_stats.hpp within_noise).
  std::optional<double> porosity_gain_stderr;
  bool within_noise_of_next = false;
};

struct SweepFidelity {
  std::string fast = "drop", reference = "dem";
  int designs = 0;                 // packed by both
  std::optional<double> spearman;  // rank correlation of the porosities across those designs
  double max_abs_error = 0.0;      // largest |fast - reference| porosity
  std::string max_error_design;    // where it occurs ("i3_p8")
};

// `sweep --fit`: the wall correlation fitted to one method's porosities.
struct SweepWallFit {
  std::string method;
  porosity::WallFit fit;
};

struct SweepTable {
  std::vector<SweepRow> rows;               // in the order given (the grid order)
  std::optional<SweepFidelity> fidelity;    // when some design was packed by both drop and dem
  std::optional<SweepWallFit> fit;          // when asked for (fit_sweep)
};

// records in grid order; a key with a method suffix ("_drop") pairs designs across methods.
SweepTable make_sweep_table(const std::vector<SweepRecord>& records);

// The wall correlation fitted to the rows of `method` (porosity/wall_correlation_fit.hpp: designs with
// inserts, D'/d <= 8, ordered ones left out), read from the records' own D'/d and order flag.
SweepWallFit fit_sweep(const SweepTable& table, const std::string& method);

// sweep.csv, one row per design and method (grid order):
// preset,inserts,plates,method,status,rank,dprime_over_d,porosity_mean,porosity_std,porosity_gain,
// permeability_m2,permeability_gain,flow_gain_de_klerk,jeschar,sonntag,de_klerk,particles,pack_s,
// analyse_s,warnings,error,seeds,porosity_stderr,porosity_gain_stderr,within_noise_of_next
void write_sweep_csv(std::ostream& out, const SweepTable& table);
// Ranked (per method, most porous first), then fidelity, the fit, then failed designs and warnings.
void write_sweep_markdown(std::ostream& out, const SweepTable& table);
void write_sweep_text(std::ostream& out, const SweepTable& table);
// Porosity against D'/d per method, with the Jeschar, Sonntag and De Klerk curves (and the fit).
std::string sweep_svg(const SweepTable& table);
nlohmann::json sweep_json(const SweepTable& table);

}  // namespace packbed
