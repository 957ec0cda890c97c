#pragma once
// The order of a rigid step's sweeps (the solver's, and the end-of-pour projection's): rows in
// groups, groups in phases. The groups of one phase share no movable sphere, so they are swept at
// once on threads; the phases follow one another. Within a group the rows keep their order, so a
// sweep's result does not depend on the thread count.
#include <cstdint>
#include <vector>

namespace packbed::rigid {

struct SweepGroups {
  std::vector<std::int32_t> row_start;  // group g holds rows [row_start[g], row_start[g + 1])
  std::vector<int> phase_start;         // phase p holds groups [phase_start[p], phase_start[p + 1])

  int groups() const { return static_cast<int>(row_start.size()) - 1; }
  int phases() const { return static_cast<int>(phase_start.size()) - 1; }

  // Called by every thread of a parallel region: sweep(g) for each group, a phase's groups shared
  // among the threads, all threads waiting at the end of each phase.
  template <class F>
  void for_each_in_phases(F&& sweep) const {
    for (int p = 0; p < phases(); ++p) {
#pragma omp for schedule(static, 1)
      for (int g = phase_start[p]; g < phase_start[p + 1]; ++g) sweep(g);
    }
  }
};

}  // namespace packbed::rigid
