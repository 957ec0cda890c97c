#include "app/compare_table.hpp"

#include <algorithm>
#include <cmath>

#include "app/pack_run.hpp"
#include "app/seed_runs.hpp"
#include "report/table_format.hpp"

namespace packbed {
namespace {

// The packer marked as the reference; liggghts, the exported deck, is never it.
bool is_reference_method(const std::string& method) {
  const PackingMethod* m = find_packing_method(method);
  return m && m->reference;
}

std::string fixed(double v, int digits) { return fmt(("%." + std::to_string(digits) + "f").c_str(), v); }

std::string signed_fixed(double v, int digits) { return fmt(("%+." + std::to_string(digits) + "f").c_str(), v); }

// "+0.0012", or over seeds "+0.0012 ± 0.0005" and "(within noise)" below twice the standard error.
std::string error_text(const CompareRow& r) {
  if (r.error_stderr == 0) return signed_fixed(r.error_abs, 4);
  return signed_fixed(r.error_abs, 4) + " ± " + fixed(r.error_stderr, 4) + (r.within_noise ? " (within noise)" : "");
}

// 994x, 12.5x, 0.00171x: three significant digits whatever the size.
std::string speedup_text(double v) { return fmt(v >= 100 ? "%.0fx" : "%.3gx", v); }

const CompareCell* find_cell(const CompareEntry& e, const std::string& name) {
  for (const CompareCell& c : e.cells)
    if (c.name == name) return &c;
  return nullptr;
}

TextTable summary_table(const CompareTable& t) {
  TextTable out;
  out.first_column_left = true;
  out.header = {"method", "particles", "porosity", "error vs " + (t.reference.empty() ? std::string("ref") : t.reference),
                "rel. error", "max cell error", "pack [s]", "analyse [s]", "speed-up"};
  for (const CompareRow& r : t.rows) {
    const CompareEntry& e = r.entry;
    if (!e.ran) {
      out.rows.push_back({e.method, "-", "skipped", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    out.rows.push_back({e.method + (r.is_reference ? " (ref)" : ""), std::to_string(e.particles),
                        fixed(e.porosity_mean, 4) + " ± " + fixed(e.porosity_std, 4),
                        r.is_reference ? "0" : error_text(r),
                        r.is_reference ? "0" : signed_fixed(100 * r.error_rel, 2) + " %",
                        r.is_reference ? "0" : fixed(r.max_cell_error_abs, 4), fixed(e.pack_s, 3),
                        fixed(e.analyse_s, 3), r.is_reference ? "1" : speedup_text(r.speedup)});
  }
  return out;
}

TextTable cell_table(const CompareTable& t) {
  TextTable out;
  out.first_column_left = true;
  out.header = {"cell"};
  for (const CompareRow& r : t.rows)
    if (r.entry.ran) out.header.push_back(r.entry.method);
  for (const std::string& name : t.cell_names) {
    std::vector<std::string> row{name};
    for (const CompareRow& r : t.rows) {
      if (!r.entry.ran) continue;
      const CompareCell* c = find_cell(r.entry, name);
      row.push_back(!c ? "-" : c->accessible ? fixed(c->porosity, 4) : "inaccessible");
    }
    out.rows.push_back(row);
  }
  return out;
}

}  // namespace

CompareEntry compare_entry(const PackRun& run) {
  CompareEntry e;
  e.method = run.method;
  e.ran = true;
  e.particles = static_cast<std::int64_t>(run.packing.size());
  e.porosity_mean = run.analysis.bulk_mean;
  e.porosity_std = run.analysis.bulk_std;
  e.pack_s = run.pack_s;
  e.analyse_s = run.analyse_s;
  for (const CellPorosity& c : run.analysis.cells) e.cells.push_back({c.cell.name, c.porosity, c.accessible});
  return e;
}

CompareEntry compare_entry(const std::vector<PackRun>& seed_runs) {
  CompareEntry e = compare_entry(seed_runs.front());
  if (seed_runs.size() < 2) return e;
  std::vector<std::uint64_t> excluded;
  const SeedEnsemble ensemble = ensemble_of(seed_runs, excluded);
  e.seeds = ensemble.bulk_stats.n;
  e.porosity_mean = ensemble.bulk_stats.mean;
  e.porosity_std = ensemble.bulk_stats.std;
  e.porosity_stderr = ensemble.bulk_stats.standard_error;
  for (std::size_t c = 0; c < e.cells.size() && c < ensemble.cells.size(); ++c) e.cells[c].porosity = ensemble.cells[c].porosity.mean;
  double pack = 0.0;
  for (const PackRun& r : seed_runs) pack += r.pack_s;
  e.pack_s = pack / static_cast<double>(seed_runs.size());
  if (!excluded.empty()) e.note = std::to_string(excluded.size()) + " seed(s) not analysed, left out";
  return e;
}

CompareEntry skipped_entry(const std::string& method, const std::string& note) {
  CompareEntry e;
  e.method = method;
  e.note = note;
  return e;
}

CompareTable make_compare_table(const std::vector<CompareEntry>& entries) {
  CompareTable t;
  const CompareEntry* ref = nullptr;
  for (const CompareEntry& e : entries)
    if (e.ran && is_reference_method(e.method)) ref = &e;
  for (const CompareEntry& e : entries)
    if (!ref && e.ran) ref = &e;
  if (ref) {
    t.reference = ref->method;
    for (const CompareCell& c : ref->cells) t.cell_names.push_back(c.name);
  }
  for (const CompareEntry& e : entries) {
    CompareRow r;
    r.entry = e;
    if (ref && e.ran) {
      r.is_reference = &e == ref;
      r.error_abs = e.porosity_mean - ref->porosity_mean;
      r.error_rel = ref->porosity_mean != 0 ? r.error_abs / ref->porosity_mean : 0.0;
      r.speedup = e.pack_s > 0 ? ref->pack_s / e.pack_s : 0.0;
      if (r.is_reference) r.speedup = 1.0;
      if (!r.is_reference) {
        r.error_stderr = difference_stderr(e.porosity_stderr, ref->porosity_stderr);
        r.within_noise = within_noise(r.error_abs, r.error_stderr);
      }
      for (const CompareCell& c : e.cells) {
        const CompareCell* rc = find_cell(*ref, c.name);
        if (rc && rc->accessible && c.accessible)
          r.max_cell_error_abs = std::max(r.max_cell_error_abs, std::abs(c.porosity - rc->porosity));
      }
    }
    t.rows.push_back(r);
  }
  return t;
}

void write_compare_csv(std::ostream& out, const CompareTable& t) {
  out << "method,status,reference,particles,porosity_mean,porosity_std,error_abs,error_rel,max_cell_error_abs,"
         "pack_s,analyse_s,speedup,seeds,porosity_stderr,error_stderr,within_noise";
  for (const std::string& name : t.cell_names) out << ',' << csv_field("cell:" + name);
  out << ",note\n";
  for (const CompareRow& r : t.rows) {
    const CompareEntry& e = r.entry;
    out << csv_field(e.method) << ',' << (e.ran ? "ran" : "skipped") << ',' << (r.is_reference ? 1 : 0) << ',';
    if (e.ran) {
      out << e.particles << ',' << exact(e.porosity_mean) << ',' << exact(e.porosity_std) << ','
          << exact(r.error_abs) << ',' << exact(r.error_rel) << ',' << exact(r.max_cell_error_abs) << ','
          << exact(e.pack_s) << ',' << exact(e.analyse_s) << ',' << exact(r.speedup) << ',' << e.seeds << ','
          << exact(e.porosity_stderr) << ',' << exact(r.error_stderr) << ',' << (r.within_noise ? 1 : 0);
      for (const std::string& name : t.cell_names) {
        const CompareCell* c = find_cell(e, name);
        out << ',' << (c && c->accessible ? exact(c->porosity) : "");
      }
    } else {
      out << ",,,,,,,,,,,,";
      for (std::size_t k = 0; k < t.cell_names.size(); ++k) out << ',';
    }
    out << ',' << csv_field(e.note) << '\n';
  }
}

void write_compare_markdown(std::ostream& out, const CompareTable& t) {
  out << "## Methods compared (reference: " << (t.reference.empty() ? "none" : t.reference) << ")\n\n";
  write_markdown(out, summary_table(t));
  const bool seeds = std::any_of(t.rows.begin(), t.rows.end(), [](const CompareRow& r) { return r.entry.seeds > 1; });
  if (seeds)
    out << "\nPorosity: mean ± sample std over the seeds (--repeat). Error: method minus reference (bulk "
           "means) ± its standard error, within noise below twice that; max cell error: largest absolute "
           "difference of the per-cell means. Speed-up: reference time per pour over the method's.\n";
  else
    out << "\nPorosity: mean ± sample std over the control windows. Error: method minus reference "
           "(bulk); max cell error: largest absolute per-cell difference. Speed-up: reference packing "
           "time over the method's.\n";
  for (const CompareRow& r : t.rows)
    if (!r.entry.note.empty()) out << "\n- " << r.entry.method << ": " << r.entry.note << '\n';
  if (!t.cell_names.empty()) {
    out << "\n## Porosity per cell\n\n";
    write_markdown(out, cell_table(t));
  }
}

void write_compare_text(std::ostream& out, const CompareTable& t) {
  write_text(out, summary_table(t));
  for (const CompareRow& r : t.rows)
    if (!r.entry.note.empty()) out << "note: " << r.entry.method << ": " << r.entry.note << '\n';
  if (!t.cell_names.empty()) {
    out << '\n';
    write_text(out, cell_table(t));
  }
}

}  // namespace packbed
