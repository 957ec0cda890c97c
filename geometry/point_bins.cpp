#include "geometry/point_bins.hpp"

#include <numeric>

#include "geometry/cell_grid.hpp"

namespace packbed {

void PointBins::build(const Eigen::Matrix3Xd& x, int n, double cutoff) {
  Eigen::Vector3d hi;
  if (n == 0) {
    lo.setZero();
    hi.setZero();
  } else {
    lo = x.leftCols(n).rowwise().minCoeff();
    hi = x.leftCols(n).rowwise().maxCoeff();
  }
  const std::array<int, 3> count = capped_cell_counts(hi - lo, cutoff, static_cast<std::size_t>(n), false);
  for (int k = 0; k < 3; ++k) {
    dims[k] = count[k];
    const double extent = hi[k] - lo[k];
    inv_size[k] = extent > 0 ? dims[k] / extent : 0.0;
  }
  const int cells = dims[0] * dims[1] * dims[2];
  start.assign(cells + 1, 0);
  cell_of.resize(n);
  for (int i = 0; i < n; ++i) {
    const int c = (axis_cell(x(2, i), 2) * dims[1] + axis_cell(x(1, i), 1)) * dims[0] + axis_cell(x(0, i), 0);
    cell_of[i] = c;
    ++start[c + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  sorted.resize(n);
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = i;
}

std::vector<std::int32_t> cell_order(const Eigen::Matrix3Xd& x, int n, double cutoff) {
  PointBins bins;
  bins.build(x, n, cutoff);
  return std::move(bins.sorted);
}

}  // namespace packbed
