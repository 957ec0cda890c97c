#include "app/sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "app/pack_run.hpp"
#include "app/rank_correlation.hpp"
#include "core/joined.hpp"
#include "porosity/sample_stats.hpp"
#include "report/svg_plot.hpp"
#include "report/wall_fit_report.hpp"
#include "report/table_format.hpp"
#include "porosity/correlations.hpp"

namespace packbed {
namespace {

std::string design_of(const SweepRecord& r) {
  const std::size_t cut = r.key.rfind('_');
  return cut == std::string::npos ? r.key : r.key.substr(0, cut);
}

bool has_ensembles(const SweepTable& t) {
  return std::any_of(t.rows.begin(), t.rows.end(), [](const SweepRow& r) { return r.record.seeds > 1; });
}

// The ranked view: per method in order of first appearance, most porous first; ties keep grid order.
std::vector<const SweepRow*> ranked(const SweepTable& t) {
  std::vector<std::string> methods;
  for (const SweepRow& r : t.rows)
    if (std::find(methods.begin(), methods.end(), r.record.method) == methods.end()) methods.push_back(r.record.method);
  std::vector<const SweepRow*> out;
  for (const std::string& m : methods) {
    std::vector<const SweepRow*> rows;
    for (const SweepRow& r : t.rows)
      if (r.record.method == m && r.record.ok) rows.push_back(&r);
    std::stable_sort(rows.begin(), rows.end(), [](const SweepRow* a, const SweepRow* b) { return a->rank < b->rank; });
    out.insert(out.end(), rows.begin(), rows.end());
  }
  return out;
}

// With seed ensembles the porosity is the mean ± its standard error over the seeds, the gain ± its
// standard error, and "≈ next" marks a design within noise of the next one down.
TextTable ranked_text(const SweepTable& t) {
  const bool ensembles = has_ensembles(t);
  TextTable x;
  x.header = {"rank", "method", "inserts", "plates", "D'/d", ensembles ? "porosity (± s.e.)" : "porosity", "gain",
              "k gain", "Jeschar", "Sonntag", "De Klerk", "pack [s]"};
  if (ensembles) x.header.insert(x.header.begin() + 6, {"seeds", "≈ next"});
  for (const SweepRow* r : ranked(t)) {
    const SweepRecord& c = r->record;
    const double spread = c.seeds > 1 ? c.porosity_stderr : c.porosity_std;
    std::string gain = r->porosity_gain ? fmt("%+.4f", *r->porosity_gain) : "-";
    if (r->porosity_gain && r->porosity_gain_stderr) gain += " ± " + fmt("%.4f", *r->porosity_gain_stderr);
    std::vector<std::string> row = {std::to_string(r->rank), c.method, std::to_string(c.inserts), std::to_string(c.plates),
                                    fmt("%.2f", c.dprime_over_d),
                                    fmt("%.4f", c.porosity_mean) + " ± " + (std::isfinite(spread) ? fmt("%.4f", spread) : "-"),
                                    gain,
                                    r->permeability_gain ? fmt("%+.1f %%", 100 * *r->permeability_gain) : "-",
                                    fmt("%.3f", c.jeschar), fmt("%.3f", c.sonntag), fmt("%.3f", c.de_klerk),
                                    fmt("%.2f", c.pack_s)};
    if (ensembles) row.insert(row.begin() + 6, {std::to_string(c.seeds), r->within_noise_of_next ? "≈" : ""});
    x.rows.push_back(row);
  }
  return x;
}

std::string fidelity_line(const SweepFidelity& f) {
  return "screening fidelity (" + f.fast + " against " + f.reference + ", " + std::to_string(f.designs) +
         " designs): Spearman rank correlation " + (f.spearman ? fmt("%.3f", *f.spearman) : std::string("undefined")) +
         ", largest absolute porosity error " + fmt("%.4f", f.max_abs_error) +
         (f.max_error_design.empty() ? "" : " (" + f.max_error_design + ")");
}

std::vector<std::string> notes(const SweepTable& t) {
  std::vector<std::string> lines;
  for (const SweepRow& r : t.rows) {
    if (!r.record.ok) lines.push_back(r.record.key + ": not packed: " + r.record.error);
    for (const std::string& w : r.record.warnings) lines.push_back(r.record.key + ": warning: " + w);
  }
  return lines;
}

}  // namespace

SweepTable make_sweep_table(const std::vector<SweepRecord>& records) {
  SweepTable t;
  for (const SweepRecord& r : records) t.rows.push_back({r, 0, std::nullopt, std::nullopt, std::nullopt, false});
  // Ranks per method: most porous first, ties by grid order.
  std::map<std::string, std::vector<SweepRow*>> by_method;
  for (SweepRow& r : t.rows)
    if (r.record.ok) by_method[r.record.method].push_back(&r);
  for (auto& [method, rows] : by_method) {
    std::stable_sort(rows.begin(), rows.end(), [](const SweepRow* a, const SweepRow* b) {
      return a->record.porosity_mean > b->record.porosity_mean;
    });
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k]->rank = static_cast<int>(k + 1);
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
      const SweepRecord &a = rows[k]->record, &b = rows[k + 1]->record;
      rows[k]->within_noise_of_next =
          within_noise(a.porosity_mean - b.porosity_mean, difference_stderr(a.porosity_stderr, b.porosity_stderr));
    }
  }
  for (SweepRow& r : t.rows) {
    if (!r.record.ok) continue;
    for (const SweepRow& base : t.rows)
      if (base.record.ok && base.record.inserts == 0 && base.record.plates == r.record.plates &&
          base.record.method == r.record.method) {
        r.porosity_gain = r.record.porosity_mean - base.record.porosity_mean;
        if (r.record.seeds > 1 && base.record.seeds > 1 && &base != &r)
          r.porosity_gain_stderr = difference_stderr(r.record.porosity_stderr, base.record.porosity_stderr);
        if (base.record.permeability > 0) r.permeability_gain = r.record.permeability / base.record.permeability - 1;
        break;
      }
  }
  // Fidelity: designs packed by the reference and by a fast method, the first other packer of the
  // method list that ran (drop before rigid).
  SweepFidelity f;
  auto ran = [&](const std::string& method) {
    return std::any_of(t.rows.begin(), t.rows.end(), [&](const SweepRow& r) { return r.record.method == method; });
  };
  for (const PackingMethod& m : packing_methods())
    if (m.reference) f.reference = m.name;
  for (const PackingMethod& m : packing_methods())
    if (!m.reference && ran(m.name)) {
      f.fast = m.name;
      break;
    }
  std::vector<double> fast, reference;
  for (const SweepRow& a : t.rows) {
    if (!a.record.ok || a.record.method != f.fast) continue;
    for (const SweepRow& b : t.rows)
      if (b.record.ok && b.record.method == f.reference && design_of(b.record) == design_of(a.record)) {
        fast.push_back(a.record.porosity_mean);
        reference.push_back(b.record.porosity_mean);
        const double e = std::abs(a.record.porosity_mean - b.record.porosity_mean);
        if (f.max_error_design.empty() || e > f.max_abs_error) {
          f.max_abs_error = e;
          f.max_error_design = design_of(a.record);
        }
      }
  }
  if (!fast.empty()) {
    f.designs = static_cast<int>(fast.size());
    f.spearman = spearman_rank_correlation(fast, reference);
    t.fidelity = f;
  }
  return t;
}

SweepWallFit fit_sweep(const SweepTable& t, const std::string& method) {
  std::vector<porosity::WallFitPoint> candidates;
  for (const SweepRow& row : t.rows) {
    const SweepRecord& r = row.record;
    if (r.method != method) continue;
    porosity::WallFitPoint p;
    p.design = design_of(r);
    p.inserts = r.inserts;
    p.gap_over_d = r.dprime_over_d;
    p.porosity = r.porosity_mean;
    p.ordered = r.ordered;
    p.crystal_fraction = r.crystal_fraction;
    if (!r.ok) p.not_packed = r.error.empty() ? "failed" : r.error;
    candidates.push_back(p);
  }
  return {method, porosity::fit_wall_correlation(porosity::select_wall_fit_points(candidates))};
}

void write_sweep_csv(std::ostream& out, const SweepTable& t) {
  out << "preset,inserts,plates,method,status,rank,dprime_over_d,porosity_mean,porosity_std,porosity_gain,"
         "permeability_m2,permeability_gain,flow_gain_de_klerk,jeschar,sonntag,de_klerk,particles,pack_s,"
         "analyse_s,warnings,error,seeds,porosity_stderr,porosity_gain_stderr,within_noise_of_next\n";
  for (const SweepRow& r : t.rows) {
    const SweepRecord& c = r.record;
    out << csv_field(c.preset) << ',' << c.inserts << ',' << c.plates << ',' << c.method << ','
        << (c.ok ? "ok" : "failed") << ',';
    if (c.ok)
      out << r.rank << ',' << exact(c.dprime_over_d) << ',' << exact(c.porosity_mean) << ','
          << exact(c.porosity_std) << ',' << exact(r.porosity_gain) << ',' << exact(c.permeability) << ','
          << exact(r.permeability_gain) << ',' << exact(c.flow_gain_de_klerk) << ',' << exact(c.jeschar) << ','
          << exact(c.sonntag) << ',' << exact(c.de_klerk) << ',' << c.particles << ',' << exact(c.pack_s) << ','
          << exact(c.analyse_s);
    else
      out << ",,,,,,,,,,,,,";
    out << ',' << csv_field(joined(c.warnings, "; ")) << ',' << csv_field(c.error) << ',' << c.seeds << ','
        << (c.ok ? exact(c.porosity_stderr) : std::string()) << ',' << exact(r.porosity_gain_stderr) << ','
        << (c.ok ? (r.within_noise_of_next ? "1" : "0") : "") << '\n';
  }
}

void write_sweep_markdown(std::ostream& out, const SweepTable& t) {
  out << "## Designs ranked by bulk porosity\n\n";
  write_markdown(out, ranked_text(t));
  if (has_ensembles(t))
    out << "\nPorosity: mean over the seeds' bulk porosities ± its standard error (with one seed: ± the "
           "sample std over the control windows). Gain: porosity minus that of the design without inserts "
           "(same plates, same method) ± its standard error. ≈ next: the difference to the next design down "
           "is below twice its standard error, so their order is not resolved by these seeds. k gain: "
           "Kozeny–Carman (Mehta–Hawley) permeability of the first seed relative to that design. Correlations "
           "at D'/d (free-area mean over the accessible cells).\n";
  else
    out << "\nPorosity: mean ± sample std over the control windows. Gain: porosity minus that of the design "
           "without inserts (same plates, same method); k gain: Kozeny–Carman (Mehta–Hawley) permeability "
           "relative to that design. Correlations at D'/d (free-area mean over the accessible cells).\n";
  if (t.fidelity) out << "\n" << fidelity_line(*t.fidelity) << "\n";
  if (t.fit) write_wall_fit_markdown(out, t.fit->fit, t.fit->method);
  const std::vector<std::string> n = notes(t);
  if (!n.empty()) {
    out << "\n## Notes\n\n";
    for (const std::string& line : n) out << "- " << line << '\n';
  }
}

void write_sweep_text(std::ostream& out, const SweepTable& t) {
  write_text(out, ranked_text(t));
  if (t.fidelity) out << fidelity_line(*t.fidelity) << '\n';
  if (t.fit) out << wall_fit_line(t.fit->fit, t.fit->method) << '\n';
  for (const std::string& line : notes(t)) out << line << '\n';
}

std::string sweep_svg(const SweepTable& t) {
  std::vector<PlotSeries> series;
  std::map<std::string, std::size_t> index;
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepRow& r : t.rows) {
    if (!r.record.ok || !std::isfinite(r.record.dprime_over_d)) continue;
    auto it = index.find(r.record.method);
    if (it == index.end()) {
      it = index.emplace(r.record.method, series.size()).first;
      PlotSeries s;
      s.label = r.record.method;
      s.line = false;
      s.markers = true;
      series.push_back(s);
    }
    series[it->second].x.push_back(r.record.dprime_over_d);
    series[it->second].y.push_back(r.record.porosity_mean);
    lo = std::min(lo, r.record.dprime_over_d);
    hi = std::max(hi, r.record.dprime_over_d);
  }
  if (lo <= hi) {
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    PlotSeries j{"Jeschar", {}, {}, true, false, true}, s{"Sonntag", {}, {}, true, false, true},
        k{"De Klerk", {}, {}, true, false, true};
    for (int i = 0; i <= 100; ++i) {
      const double x = lo + (hi - lo) * i / 100.0;
      for (PlotSeries* c : {&j, &s, &k}) c->x.push_back(x);
      j.y.push_back(porosity::jeschar_porosity(x));
      s.y.push_back(porosity::sonntag_porosity(x));
      k.y.push_back(porosity::de_klerk_porosity(x));
    }
    series.push_back(j);
    series.push_back(s);
    series.push_back(k);
  }
  if (t.fit && t.fit->fit.ok) {
    series.push_back(wall_fit_series(t.fit->fit));
    series.back().label = "fit (" + t.fit->method + ")";
  }
  return plot_svg(series, {"Bulk porosity against D'/d", "D'/d", "porosity", 1.0, std::nullopt, std::nullopt});
}

nlohmann::json sweep_json(const SweepTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SweepRow& r : t.rows) {
    nlohmann::json j = to_json(r.record);
    j.erase("scene");
    j["rank"] = r.rank;
    j["porosity_gain"] = r.porosity_gain ? nlohmann::json(*r.porosity_gain) : nlohmann::json(nullptr);
    j["permeability_gain"] = r.permeability_gain ? nlohmann::json(*r.permeability_gain) : nlohmann::json(nullptr);
    j["porosity_gain_stderr"] = r.porosity_gain_stderr ? nlohmann::json(*r.porosity_gain_stderr) : nlohmann::json(nullptr);
    j["within_noise_of_next"] = r.within_noise_of_next;
    rows.push_back(j);
  }
  nlohmann::json out = {{"designs", rows}};
  if (t.fidelity)
    out["fidelity"] = {{"fast", t.fidelity->fast},
                       {"reference", t.fidelity->reference},
                       {"designs", t.fidelity->designs},
                       {"spearman", t.fidelity->spearman ? nlohmann::json(*t.fidelity->spearman) : nlohmann::json(nullptr)},
                       {"max_abs_error", t.fidelity->max_abs_error},
                       {"max_abs_error_design", t.fidelity->max_error_design}};
  else
    out["fidelity"] = nullptr;
  if (t.fit) {
    out["fit"] = to_json(t.fit->fit);
    out["fit"]["method"] = t.fit->method;
  }
  return out;
}

}  // namespace packbed
