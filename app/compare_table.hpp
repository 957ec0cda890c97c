#pragma once
// The table of `packbed compare`: one row per method on the same scene and seed, with the error and
// the speed-up of each method against the reference method (dem when it ran, else the first).
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace packbed {

struct PackRun;

struct CompareCell {
  std::string name;
  double porosity = 0.0;
  bool accessible = true;
};

// One method's figures, or a method that was skipped (ran = false, note says why).
struct CompareEntry {
  std::string method;
  bool ran = false;
  std::string note;
  std::int64_t particles = 0;
  double porosity_mean = 0.0, porosity_std = 0.0;
  // Over seeds (--repeat K > 1): porosity_mean/std are the seeds' mean and std, this the standard
  // error of the mean, cells the seeds' means, pack_s the mean time of one pour. One seed: 0.
  int seeds = 1;
  double porosity_stderr = 0.0;
  double pack_s = 0.0, analyse_s = 0.0;
  std::vector<CompareCell> cells;
};

struct CompareRow {
  CompareEntry entry;
  bool is_reference = false;
  double error_abs = 0.0;        // porosity_mean - reference porosity_mean
  double error_rel = 0.0;        // error_abs / reference porosity_mean
  double max_cell_error_abs = 0.0;  // largest |cell porosity - reference cell porosity| over accessible cells
  // Over seeds: the standard error of error_abs, and whether |error_abs| is below twice it.
  double error_stderr = 0.0;
  bool within_noise = false;
  double speedup = 1.0;          // reference pack_s / pack_s
};

struct CompareTable {
  std::string reference;  // method name; empty when no method ran
  std::vector<CompareRow> rows;
  std::vector<std::string> cell_names;  // of the first method that ran
};

CompareEntry compare_entry(const PackRun& run);
// A method poured over several seeds: the first run's counts, the seeds' statistics.
CompareEntry compare_entry(const std::vector<PackRun>& seed_runs);
CompareEntry skipped_entry(const std::string& method, const std::string& note);

// Reference: "dem" if it ran, otherwise the first entry that ran.
CompareTable make_compare_table(const std::vector<CompareEntry>& entries);

// compare.csv: method,status,particles,porosity_mean,porosity_std,error_abs,error_rel,
// max_cell_error_abs,pack_s,analyse_s,speedup,seeds,porosity_stderr,error_stderr,within_noise, then
// one column per cell ("cell:<name>"), then note.
// Numbers with 17 significant digits, so the file reproduces the runs exactly.
void write_compare_csv(std::ostream& out, const CompareTable& table);
void write_compare_markdown(std::ostream& out, const CompareTable& table);
void write_compare_text(std::ostream& out, const CompareTable& table);

}  // namespace packbed
