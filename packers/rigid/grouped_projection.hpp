#pragma once
// The end-of-pour overlap projection, on threads.
//
// With every sphere movable, the last projection runs thousands of sweeps over every contact of
// the bed (the pour leaves it compressed a little everywhere, and a sweep moves that excess about
// one layer). It works on a copy: the spheres in the world's solver slots, slab by slab, so that
// the threads write far apart in memory, and the contacts in the world's sweep groups. (Swept on
// the world's own arrays, where the spheres are in index order, two threads' writes shared cache
// lines and took 2.7 times as long as one thread's sweeps in the contacts' order.) The groups of a
// phase share no sphere and are swept at once (sweep_groups.hpp); the order depends on the
// contacts alone, so the result is the same for any thread count.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "geometry/wall_set.hpp"
#include "packers/rigid/sweep_groups.hpp"

namespace packbed::rigid {

class GroupedProjection {
 public:
  struct Body {
    Vec3 x;
    double r = 0, inv_mass = 0;
    std::int32_t moved_in = -1;  // the last sweep that moved it (-1: none)
  };
  struct Pair {
    std::int32_t a = 0, b = 0;  // body slots; b < 0: the wall -1 - b
    std::int32_t clear_in = -1;  // the sweep that last found it clear, if none since pushed it (else -1)
  };
  std::vector<Body>& bodies() { return bodies_; }
  std::vector<Pair>& pairs() { return pairs_; }  // in sweep order, group by group

  // Sweeps in the order of `groups` until one moves nothing, or max_sweeps. Returns the sweeps run;
  // `pushes` counts the pushes.
  int run(const SweepGroups& groups, const WallSet& walls, int max_sweeps, double tolerance_rel, int threads,
          std::int64_t& pushes);

 private:
  std::int64_t sweep(std::int32_t begin, std::int32_t end, const WallSet& walls, double tolerance_rel, int sweep_index);

  std::vector<Body> bodies_;
  std::vector<Pair> pairs_;
};

}  // namespace packbed::rigid
