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

int GroupedProjection::run(const std::vector<std::int32_t>& group_start, const WallSet& walls, int max_sweeps,
                           double tolerance_rel, int threads, std::int64_t& pushes) {
  const int groups = static_cast<int>(group_start.size()) - 2;
  threads = pairs_.size() >= 1024 ? std::max(1, threads) : 1;
  std::vector<std::int64_t> group_pushes(static_cast<std::size_t>(groups) + 1);
  int sweeps = 0;
  bool moved = true;
  while (moved && sweeps < max_sweeps) {
    ++sweeps;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
    for (int g = 0; g < groups; ++g) group_pushes[g] = sweep(group_start[g], group_start[g + 1], walls, tolerance_rel);
    group_pushes[groups] = sweep(group_start[groups], group_start[groups + 1], walls, tolerance_rel);
    std::int64_t sweep_pushes = 0;
    for (const std::int64_t count : group_pushes) sweep_pushes += count;
    pushes += sweep_pushes;
    moved = sweep_pushes > 0;
  }
  return sweeps;
}

}  // namespace packbed::rigid
