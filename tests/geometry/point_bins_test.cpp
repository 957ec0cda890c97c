// PointBins / cell_order: a permutation in cell order (z slowest), and every pair of points closer
// than the cutoff in the same or adjacent cells, checked by brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "core/rng.hpp"
#include "core/vec.hpp"
#include "geometry/point_bins.hpp"

using namespace packbed;

TEST_CASE("cell order is a permutation sorted by cell, and close points share or touch cells", "[unit]") {
  Rng rng(7);
  const int n = 1500;
  Eigen::Matrix3Xd x(3, n + 1);
  for (int i = 0; i < n; ++i) x.col(i) = Vec3(rng.uniform(0, 0.02), rng.uniform(-0.01, 0.01), rng.uniform(0, 0.05));
  x.col(n) = Vec3(5.0, 5.0, 5.0);  // not binned: only the first n columns count
  const double cutoff = 2.2e-3;
  PointBins bins;
  bins.build(x, n, cutoff);
  const std::vector<std::int32_t> order = cell_order(x, n, cutoff);  // bins the same way
  std::vector<std::int32_t> ids = order;
  std::sort(ids.begin(), ids.end());
  std::vector<std::int32_t> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  REQUIRE(ids == identity);
  // Cells along the order never decrease, and z is the slowest axis: heights rise through the order.
  for (int s = 1; s < n; ++s) REQUIRE(bins.cell_of[order[s - 1]] <= bins.cell_of[order[s]]);
  CHECK(x(2, order.front()) < 0.005);
  CHECK(x(2, order.back()) > 0.045);
  const int dx = bins.dims[0], dy = bins.dims[1];
  auto coords = [&](int i) {
    const int c = bins.cell_of[i];
    return std::array<int, 3>{c % dx, (c / dx) % dy, c / (dx * dy)};
  };
  int close_pairs = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if ((x.col(i) - x.col(j)).norm() >= cutoff) continue;
      ++close_pairs;
      const auto a = coords(i), b = coords(j);
      for (int k = 0; k < 3; ++k) REQUIRE(std::abs(a[k] - b[k]) <= 1);
    }
  CHECK(close_pairs > 100);
}
