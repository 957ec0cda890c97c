#pragma once
// The porosity of one design over pours that differ only in their seed. Two pours of the same
// design differ by more than the spread of one bed's control windows, so an effect of the walls is
// only real when it stands out of this spread (compare the means with their standard errors).
#include <cstdint>
#include <string>
#include <vector>

#include "porosity/analysis.hpp"
#include "porosity/sample_stats.hpp"

namespace packbed {

struct CellEnsemble {
  std::string name;
  std::vector<double> values;  // per seed
  SampleStats porosity;
};

struct SeedEnsemble {
  std::vector<std::uint64_t> seeds;  // the pours that count, in seed order
  std::vector<double> bulk;          // bulk porosity per seed
  SampleStats bulk_stats;
  std::vector<CellEnsemble> cells;   // every cell of the scene, in the analysis' order
};

// reports[k] is the analysis of the pour with seeds[k]; all of one scene (the same cells).
SeedEnsemble seed_ensemble(const std::vector<std::uint64_t>& seeds, const std::vector<const AnalysisReport*>& reports);

}  // namespace packbed
