#include "packers/rigid/sphere_bins.hpp"

namespace packbed::rigid {

void SphereBins::rebuild(const Vec3& lo, const Vec3& hi, double cell, double max_cells,
                         const std::vector<std::int32_t>& resting, const std::vector<Vec3>& x,
                         const std::vector<double>& r) {
  lo_ = lo;
  cell_ = cell;
  double count[3];
  for (int k = 0; k < 3; ++k) count[k] = std::max(1.0, std::ceil((hi[k] - lo[k]) / cell_));
  // A sphere flown far away widens the cells instead of allocating an enormous grid.
  while (count[0] * count[1] * count[2] > max_cells) {
    const int k = static_cast<int>(std::max_element(count, count + 3) - count);
    count[k] = std::max(1.0, std::ceil(count[k] / 2));
  }
  for (int k = 0; k < 3; ++k) {
    dims_[k] = static_cast<int>(count[k]);
    cell_ = std::max(cell_, (hi[k] - lo[k]) / dims_[k]);
  }
  fill(resting, x, r, resting_start_, resting_);
  moving_start_.assign(resting_start_.size(), 0);
  moving_.clear();
}

// Counting sort of the ids by cell, ascending id order kept within a cell.
void SphereBins::fill(const std::vector<std::int32_t>& ids, const std::vector<Vec3>& x, const std::vector<double>& r,
                      std::vector<std::int32_t>& start, std::vector<Entry>& entries) {
  const int cells = dims_[0] * dims_[1] * dims_[2];
  start.assign(cells + 1, 0);
  cell_of_.resize(ids.size());
  for (std::size_t e = 0; e < ids.size(); ++e) {
    cell_of_[e] = flat(x[ids[e]]);
    ++start[cell_of_[e] + 1];
  }
  for (int c = 0; c < cells; ++c) start[c + 1] += start[c];
  entries.resize(ids.size());
  cursor_.assign(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < ids.size(); ++e) {
    const std::int32_t id = ids[e];
    entries[cursor_[cell_of_[e]]++] = Entry{x[id].x(), x[id].y(), x[id].z(), r[id], id};
  }
}

}  // namespace packbed::rigid
