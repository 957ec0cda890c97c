#include "app/seed_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <iostream>
#include <mutex>
#include <thread>

#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "report/analysis_report.hpp"

namespace packbed {

void check_repeat(int repeat) {
  if (repeat < 1 || repeat > kMaxRepeat)
    throw InputError("--repeat", "must be from 1 to " + std::to_string(kMaxRepeat) + " pours (got " +
                                     std::to_string(repeat) + ")");
}

std::vector<PackRun> pack_seeds(const Scene& scene, const std::string& method, int repeat, int threads,
                                const AnalysisOptions& analysis, bool print_progress) {
  check_repeat(repeat);
  const int cores = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int workers = std::min(repeat, cores);
  const int threads_per_pour = std::max(1, cores / workers);
  std::vector<PackRun> runs(repeat);
  std::vector<std::exception_ptr> errors(repeat);
  std::atomic<int> next{0};
  std::mutex print;
  int done = 0;
  auto work = [&] {
    for (int k = next++; k < repeat; k = next++) {
      Scene seeded = scene;
      seeded.seed = scene.seed + static_cast<std::uint64_t>(k);
      try {
        runs[k] = pack_and_analyse(seeded, method, threads_per_pour, Progress{}, analysis);
      } catch (...) {
        errors[k] = std::current_exception();
        continue;
      }
      const std::lock_guard<std::mutex> lock(print);
      ++done;
      if (print_progress)
        std::cerr << "packbed: seed " << seeded.seed << " packed in " << number_text(runs[k].pack_s, 3) << " s"
                << (runs[k].analysis_error.empty() ? ", bulk porosity " + number_text(runs[k].analysis.bulk_mean, 4)
                                                    : ", not analysed")
                << " (" << done << " of " << repeat << ")\n";
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return runs;
}

SeedEnsemble ensemble_of(const std::vector<PackRun>& runs, std::vector<std::uint64_t>& excluded) {
  std::vector<std::uint64_t> seeds;
  std::vector<const AnalysisReport*> reports;
  excluded.clear();
  for (const PackRun& r : runs) {
    if (r.analysis_error.empty()) {
      seeds.push_back(r.scene.seed);
      reports.push_back(&r.analysis);
    } else {
      excluded.push_back(r.scene.seed);
    }
  }
  return seed_ensemble(seeds, reports);
}

nlohmann::json ensemble_json(const std::vector<PackRun>& runs) {
  std::vector<std::uint64_t> excluded;
  nlohmann::json j = to_json(ensemble_of(runs, excluded));
  j["excluded_seeds"] = excluded;
  return j;
}

}  // namespace packbed
