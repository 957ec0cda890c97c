// CellGrid neighbour candidates against brute force on random spheres (nanoflann-style).
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "core/rng.hpp"
#include "geometry/cell_grid.hpp"

using namespace packbed;

TEST_CASE("cell grid neighbours vs brute force", "[unit]") {
  Rng rng(41);
  const Vec3 lo(-0.06, -0.06, 0.0), hi(0.06, 0.06, 0.1);
  for (double cell : {0.003, 0.0071, 0.05, 0.5}) {
    CellGrid grid(lo, hi, cell);
    std::vector<Vec3> pts;
    for (int k = 0; k < 2000; ++k) {
      // Some points stray outside the box; they must still be found.
      pts.emplace_back(rng.uniform(-0.065, 0.065), rng.uniform(-0.065, 0.065), rng.uniform(-0.005, 0.105));
      grid.insert(k, pts.back());
    }
    for (int q = 0; q < 300; ++q) {
      const Vec3 x(rng.uniform(-0.07, 0.07), rng.uniform(-0.07, 0.07), rng.uniform(-0.01, 0.11));
      const double reach = rng.uniform(0.0, 0.012);
      std::vector<int> found, seen;
      grid.for_each_candidate(x, reach, [&](std::int32_t id) {
        seen.push_back(id);
        if ((pts[id] - x).norm() <= reach) found.push_back(id);
      });
      std::vector<int> expected;
      for (int k = 0; k < static_cast<int>(pts.size()); ++k)
        if ((pts[k] - x).norm() <= reach) expected.push_back(k);
      std::sort(found.begin(), found.end());
      std::sort(seen.begin(), seen.end());
      INFO("cell " << cell << ", query " << x.transpose() << ", reach " << reach);
      CHECK(found == expected);
      CHECK(std::adjacent_find(seen.begin(), seen.end()) == seen.end());  // each id once
    }
  }
}

TEST_CASE("cell grid: clear empties, reset resizes", "[unit]") {
  CellGrid grid(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.1);
  CHECK(grid.cells_along(0) == 10);
  grid.insert(7, Vec3(0.5, 0.5, 0.5));
  int n = 0;
  grid.for_each_candidate(Vec3(0.5, 0.5, 0.5), 0.01, [&](std::int32_t id) { n += id == 7; });
  CHECK(n == 1);
  grid.clear();
  n = 0;
  grid.for_each_candidate(Vec3(0.5, 0.5, 0.5), 2.0, [&](std::int32_t) { ++n; });
  CHECK(n == 0);
  grid.reset(Vec3(0, 0, 0), Vec3(1, 2, 0.05), 0.25);
  CHECK(grid.cells_along(0) == 4);
  CHECK(grid.cells_along(1) == 8);
  CHECK(grid.cells_along(2) == 1);
  grid.insert(1, Vec3(1e30, -1e30, 0));  // far outside: lands in a boundary cell, no overflow
  n = 0;
  grid.for_each_candidate(Vec3(1, 0, 0), 0.01, [&](std::int32_t id) { n += id == 1; });
  CHECK(n == 1);
}
