#pragma once
// `--repeat K`: K pours of one design with seeds seed, seed+1, ..., seed+K-1, spread over the cores
// (one pour per core when there are at least as many pours as cores). Every packer gives the same
// bed for a seed whatever its thread count, so how the pours are spread does not change a number.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/pack_run.hpp"
#include "porosity/seed_ensemble.hpp"

namespace packbed {

// The largest --repeat accepted.
inline constexpr int kMaxRepeat = 1000;

// Throws InputError("--repeat") outside 1..kMaxRepeat; call before packing.
void check_repeat(int repeat);

// The runs in seed order. `threads` is the total (0 = all cores); a progress line per seed goes to
// stderr unless `print_progress` is false (a sweep prints its own).
std::vector<PackRun> pack_seeds(const Scene& scene, const std::string& method, int repeat, int threads,
                                const AnalysisOptions& analysis = AnalysisOptions{}, bool print_progress = true);

// The ensemble of the runs whose analysis succeeded (the others are named in `excluded`).
SeedEnsemble ensemble_of(const std::vector<PackRun>& runs, std::vector<std::uint64_t>& excluded);

// report.json's porosity.ensemble for these runs, with "excluded_seeds".
nlohmann::json ensemble_json(const std::vector<PackRun>& runs);

}  // namespace packbed
