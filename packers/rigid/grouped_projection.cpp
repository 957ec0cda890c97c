#include "packers/rigid/grouped_projection.hpp"

#include <algorithm>

#include "packers/rigid/overlap_push.hpp"

namespace packbed::rigid {

// A pair found clear, neither of whose spheres has moved since, is clear again: passed over (most
// of the bed in the last few hundred sweeps, where the excess is left in a few places only). A
// move in the sweep of the check may have come after it, so only moves in earlier sweeps count.
std::int64_t GroupedProjection::sweep(std::int32_t begin, std::int32_t end, const WallSet& walls,
                                      double tolerance_rel, int sweep_index) {
  std::int64_t pushes = 0;
  for (std::int32_t p = begin; p < end; ++p) {
    Pair& pair = pairs_[p];
    Body& a = bodies_[pair.a];
    if (pair.clear_in >= 0 && a.moved_in < pair.clear_in && (pair.b < 0 || bodies_[pair.b].moved_in < pair.clear_in))
      continue;
    bool pushed = false;
    if (pair.b < 0) {
      pushed = push_off_wall(walls.walls[-1 - pair.b], a.x, a.r, tolerance_rel);
    } else {
      Body& b = bodies_[pair.b];
      Vec3 n;
      const double push = pair_push(a.x, a.r, b.x, b.r, tolerance_rel, n);
      if (push > 0) {
        part_pair(a.x, a.inv_mass, b.x, b.inv_mass, push, n);
        b.moved_in = sweep_index;
        pushed = true;
      }
    }
    if (pushed) {
      a.moved_in = sweep_index;
      pair.clear_in = -1;
      ++pushes;
    } else {
      pair.clear_in = sweep_index;
    }
  }
  return pushes;
}

int GroupedProjection::run(const SweepGroups& groups, const WallSet& walls, int max_sweeps, double tolerance_rel,
                           int threads, std::int64_t& pushes) {
  threads = pairs_.size() >= 1024 ? std::max(1, threads) : 1;
  std::vector<std::int64_t> group_pushes(static_cast<std::size_t>(groups.groups()));
  const std::vector<std::int32_t>& row_start = groups.row_start;
  int sweeps = 0;
  bool moved = true;
#pragma omp parallel num_threads(threads)
  while (moved && sweeps < max_sweeps) {
    groups.for_each_in_phases(
        [&](int g) { group_pushes[g] = sweep(row_start[g], row_start[g + 1], walls, tolerance_rel, sweeps + 1); });
#pragma omp single
    {
      ++sweeps;
      std::int64_t sweep_pushes = 0;
      for (const std::int64_t count : group_pushes) sweep_pushes += count;
      pushes += sweep_pushes;
      moved = sweep_pushes > 0;
    }
  }
  return sweeps;
}

}  // namespace packbed::rigid
