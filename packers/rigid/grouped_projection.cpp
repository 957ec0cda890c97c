#include "packers/rigid/grouped_projection.hpp"

#include <algorithm>

#include "packers/rigid/overlap_push.hpp"

namespace packbed::rigid {

std::int64_t GroupedProjection::sweep(std::int32_t begin, std::int32_t end, const WallSet& walls,
                                      double tolerance_rel) {
  std::int64_t pushes = 0;
  for (std::int32_t p = begin; p < end; ++p) {
    const Pair& pair = pairs_[p];
    Body& a = bodies_[pair.a];
    if (pair.b < 0) {
      pushes += push_off_wall(walls.walls[-1 - pair.b], a.x, a.r, tolerance_rel) ? 1 : 0;
      continue;
    }
    Body& b = bodies_[pair.b];
    Vec3 n;
    const double push = pair_push(a.x, a.r, b.x, b.r, tolerance_rel, n);
    if (push == 0) continue;
    part_pair(a.x, a.inv_mass, b.x, b.inv_mass, push, n);
    ++pushes;
  }
  return pushes;
}

int GroupedProjection::run(const SweepGroups& groups, const WallSet& walls, int max_sweeps, double tolerance_rel,
                           int threads, std::int64_t& pushes) {
  threads = pairs_.size() >= 1024 ? std::max(1, threads) : 1;
  std::vector<std::int64_t> group_pushes(static_cast<std::size_t>(groups.groups()));
  const std::vector<std::int32_t>& start = groups.row_start;
  int sweeps = 0;
  bool moved = true;
#pragma omp parallel num_threads(threads)
  while (moved && sweeps < max_sweeps) {
    groups.for_each_in_phases([&](int g) { group_pushes[g] = sweep(start[g], start[g + 1], walls, tolerance_rel); });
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
