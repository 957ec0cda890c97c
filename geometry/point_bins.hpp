#pragma once
// Points binned into a box of cells at least `cutoff` wide along each axis (z slowest, x fastest),
// so every point within `cutoff` of a point lies in its own or one of the 26 adjacent cells. The
// box is the points' bounding box, and the cell count is bounded by the number of points: a point
// that flew far away widens the cells instead of allocating an enormous grid
// (cell_grid.hpp capped_cell_counts).
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace packbed {

struct PointBins {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d inv_size = Eigen::Vector3d::Zero();
  int dims[3] = {1, 1, 1};
  std::vector<std::int32_t> start;   // cell c holds sorted[start[c] .. start[c+1])
  std::vector<std::int32_t> sorted;  // point ids ordered by cell, ascending id within a cell
  std::vector<std::int32_t> cell_of;

  int axis_cell(double v, int k) const {
    const int c = static_cast<int>((v - lo[k]) * inv_size[k]);
    return std::clamp(c, 0, dims[k] - 1);
  }

  // Bins the first n columns of x.
  void build(const Eigen::Matrix3Xd& x, int n, double cutoff);
};

// The first n points in cell order (PointBins::sorted): order[new_slot] = old slot. Points close in
// space get close slots, so arrays laid out in this order are walked nearly in memory order.
std::vector<std::int32_t> cell_order(const Eigen::Matrix3Xd& x, int n, double cutoff);

}  // namespace packbed
