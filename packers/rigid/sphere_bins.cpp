#include "packers/rigid/sphere_bins.hpp"

namespace packbed::rigid {

void SphereBins::rebuild(const Vec3& lo, const Vec3& hi, double cell, std::size_t spheres,
                         const std::vector<std::int32_t>& resting, const std::vector<Vec3>& x,
                         const std::vector<double>& r) {
  lo_ = lo;
  cell_ = cell;
  const std::array<int, 3> count = capped_cell_counts(hi - lo, cell_, spheres, true);
  for (int k = 0; k < 3; ++k) {
    dims_[k] = count[k];
    cell_ = std::max(cell_, (hi[k] - lo[k]) / dims_[k]);
  }
  fill(resting, x, r, resting_start_, resting_);
  moving_start_.assign(resting_start_.size(), 0);
  moving_.clear();
  outside_start_.assign(resting_start_.size(), 0);
  outside_.clear();
  new_sleepers_start_.assign(resting_start_.size(), 0);
  new_sleepers_.clear();
}

// Counting sort of the ids by cell, ascending id order kept within a cell. Each cell's count ends
// up as its end, and the scatter, walking the ids backwards, moves it down to the cell's start: one
// pass over the cells fewer than a copy of the starts as cursors (the box has up to four cells per
// sphere: about 30,000 on the full preset b bed, against some 12,500 moving spheres a step).
void SphereBins::fill(const std::vector<std::int32_t>& ids, const std::vector<Vec3>& x, const std::vector<double>& r,
                      std::vector<std::int32_t>& start, std::vector<Entry>& entries) {
  const int cells = dims_[0] * dims_[1] * dims_[2];
  start.assign(cells + 1, 0);
  cell_of_.resize(ids.size());
  for (std::size_t e = 0; e < ids.size(); ++e) {
    cell_of_[e] = flat(x[ids[e]]);
    ++start[cell_of_[e]];
  }
  for (int c = 0; c < cells; ++c) start[c + 1] += start[c];
  entries.resize(ids.size());
  for (std::size_t e = ids.size(); e-- > 0;) {
    const std::int32_t id = ids[e];
    entries[--start[cell_of_[e]]] = Entry{x[id].x(), x[id].y(), x[id].z(), r[id], id};
  }
}

}  // namespace packbed::rigid
