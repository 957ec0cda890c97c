#include "porosity/cell_index.hpp"

#include <algorithm>
#include <cmath>

namespace packbed::porosity {

CellIndex::CellIndex(std::vector<RegionCell> cells) : cells_(std::move(cells)) {
  for (int i = 0; i < static_cast<int>(cells_.size()); ++i) {
    const RegionCell& c = cells_[static_cast<std::size_t>(i)];
    if (annuli_.empty() || annuli_.back().r_min != c.r_min || annuli_.back().r_max != c.r_max)
      annuli_.push_back({c.r_min, c.r_max, i, 0});
    ++annuli_.back().count;
  }
}

int CellIndex::locate(double x, double y) const {
  const double rho = std::hypot(x, y);
  auto it = std::lower_bound(annuli_.begin(), annuli_.end(), rho,
                             [](const Annulus& a, double v) { return a.r_max < v; });
  if (it == annuli_.end() || rho < it->r_min) return -1;
  if (it->count == 1 && !cells_[static_cast<std::size_t>(it->first)].split) return it->first;
  // Sectors run by angle from the first plate; theta_min of sector 0 is the smallest plate angle.
  const double t0 = cells_[static_cast<std::size_t>(it->first)].theta_min;
  double psi = std::fmod(std::atan2(y, x) - t0, 2 * M_PI);
  if (psi < 0) psi += 2 * M_PI;
  int j = it->count - 1;
  for (int k = 1; k < it->count; ++k)
    if (cells_[static_cast<std::size_t>(it->first + k)].theta_min - t0 > psi) {
      j = k - 1;
      break;
    }
  const int idx = it->first + j;
  return contains(cells_[static_cast<std::size_t>(idx)], x, y) ? idx : -1;
}

}  // namespace packbed::porosity
