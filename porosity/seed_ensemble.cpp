#include "porosity/seed_ensemble.hpp"

#include <stdexcept>

namespace packbed {

SeedEnsemble seed_ensemble(const std::vector<std::uint64_t>& seeds, const std::vector<const AnalysisReport*>& reports) {
  if (seeds.size() != reports.size()) throw std::invalid_argument("seed_ensemble: one report per seed");
  SeedEnsemble e;
  e.seeds = seeds;
  for (const AnalysisReport* r : reports) e.bulk.push_back(r->bulk_mean);
  e.bulk_stats = sample_stats(e.bulk);
  if (reports.empty()) return e;
  for (std::size_t c = 0; c < reports.front()->cells.size(); ++c) {
    CellEnsemble cell;
    cell.name = reports.front()->cells[c].cell.name;
    for (const AnalysisReport* r : reports) {
      if (r->cells.size() != reports.front()->cells.size() || r->cells[c].cell.name != cell.name)
        throw std::invalid_argument("seed_ensemble: the reports have different cells");
      cell.values.push_back(r->cells[c].porosity);
    }
    cell.porosity = sample_stats(cell.values);
    e.cells.push_back(std::move(cell));
  }
  return e;
}

}  // namespace packbed
