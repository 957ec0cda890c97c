#include "porosity/bed_level.hpp"

#include <algorithm>
#include <cmath>

namespace packbed::porosity {
namespace {

double top_of(const Packing& p, Eigen::Index i) { return p.centres(2, i) + p.radii[i]; }

// Polar patches of one cell, about `width` on a side: rings across the radial extent, each cut into
// arcs along the angular extent.
class Patches {
 public:
  Patches(const RegionCell& cell, double width) : cell_(cell) {
    span_ = cell.split ? cell.theta_max - cell.theta_min : 2 * M_PI;
    rings_ = std::max(1, static_cast<int>(std::floor((cell.r_max - cell.r_min) / width)));
    ring_width_ = (cell.r_max - cell.r_min) / rings_;
    for (int i = 0; i < rings_; ++i) {
      const double mid = cell.r_min + (i + 0.5) * ring_width_;
      first_.push_back(count_);
      arcs_.push_back(std::max(1, static_cast<int>(std::floor(mid * span_ / width))));
      count_ += arcs_.back();
    }
  }
  int count() const { return count_; }
  int patch_of(double x, double y) const {
    const double rho = std::hypot(x, y);
    const int i = std::clamp(static_cast<int>(std::floor((rho - cell_.r_min) / ring_width_)), 0, rings_ - 1);
    double psi = std::fmod(std::atan2(y, x) - cell_.theta_min, 2 * M_PI);
    if (psi < 0) psi += 2 * M_PI;
    const int arcs = arcs_[static_cast<std::size_t>(i)];
    const int j = std::clamp(static_cast<int>(std::floor(psi / span_ * arcs)), 0, arcs - 1);
    return first_[static_cast<std::size_t>(i)] + j;
  }

 private:
  const RegionCell& cell_;
  double span_ = 0.0, ring_width_ = 0.0;
  int rings_ = 1, count_ = 0;
  std::vector<int> first_, arcs_;
};

}  // namespace

BedLevel level_bed(const Packing& packing, const CellIndex& index, const WallSet& walls, double column_width,
                   double min_radius, double max_radius) {
  const std::vector<RegionCell>& cells = index.cells();
  BedLevel out;
  out.column_width = column_width;
  out.cells.resize(cells.size());

  // Which cells fill like the bulk.
  double widest = 0.0;
  for (const RegionCell& c : cells) widest = std::max(widest, c.max_radius);
  const double bulk_radius = std::min(max_radius, widest) * (1 - 1e-12);
  std::vector<char> slow(cells.size(), 0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    CellLevel& cl = out.cells[k];
    cl.accessible = cells[k].max_radius >= min_radius * (1 - 1e-12);
    cl.admits_all_sizes = cells[k].max_radius >= bulk_radius;
    slow[k] = cl.accessible && !cl.admits_all_sizes;
  }
  const bool any_slow = std::find(slow.begin(), slow.end(), 1) != slow.end();
  std::vector<int> home(packing.size(), -1);  // cell of each centre, only needed with slow cells
  if (any_slow)
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(packing.size()); ++i)
      home[static_cast<std::size_t>(i)] = index.locate(packing.centres(0, i), packing.centres(1, i));
  auto in_slow_cell = [&](int k) { return k >= 0 && slow[static_cast<std::size_t>(k)]; };
  // Whether the column with lower corner (x0, y0) meets a slow cell, on a grid of points w/8 apart
  // (a cell some particle fits into is wider than that).
  const double w = column_width;
  auto meets_slow_cell = [&](double x0, double y0) {
    constexpr int samples = 9;
    for (int a = 0; a < samples; ++a)
      for (int b = 0; b < samples; ++b)
        if (in_slow_cell(index.locate(x0 + w * a / (samples - 1), y0 + w * b / (samples - 1)))) return true;
    return false;
  };
  // A column fills like the bulk only if the large particles reach it: it holds one of the largest
  // tenth (by number). The narrow inner end of a wedge, even in a cell that admits every size, holds
  // only small ones. With one size every non-empty column qualifies.
  std::vector<double> radii(packing.radii.data(), packing.radii.data() + packing.radii.size());
  const auto q90 = radii.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(radii.size() - 1));
  std::nth_element(radii.begin(), q90, radii.end());
  const double large_radius = *q90;

  // Bed level over square columns on a grid centred on the axis.
  const double R = walls.radius;
  const int n = std::max(1, static_cast<int>(std::floor(2 * R / w)));
  const double start = -0.5 * n * w;
  std::vector<double> column_top(static_cast<std::size_t>(n) * n, -INFINITY);
  std::vector<char> usable(column_top.size(), 0), holds_large(column_top.size(), 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = start + i * w, y0 = start + j * w;
      const double fx = std::max(std::fabs(x0), std::fabs(x0 + w)), fy = std::max(std::fabs(y0), std::fabs(y0 + w));
      usable[static_cast<std::size_t>(i) * n + j] = fx * fx + fy * fy <= R * R && !(any_slow && meets_slow_cell(x0, y0));
    }
  double highest = -INFINITY;
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(packing.size()); ++k) {
    if (in_slow_cell(home[static_cast<std::size_t>(k)])) continue;
    const double t = top_of(packing, k);
    highest = std::max(highest, t);
    const int i = static_cast<int>(std::floor((packing.centres(0, k) - start) / w));
    const int j = static_cast<int>(std::floor((packing.centres(1, k) - start) / w));
    if (i < 0 || j < 0 || i >= n || j >= n) continue;
    double& c = column_top[static_cast<std::size_t>(i) * n + j];
    c = std::max(c, t);
    if (packing.radii[k] >= large_radius) holds_large[static_cast<std::size_t>(i) * n + j] = 1;
  }
  for (std::size_t k = 0; k < usable.size(); ++k) usable[k] = usable[k] && holds_large[k];
  const bool any_usable = std::find(usable.begin(), usable.end(), 1) != usable.end();
  out.level = INFINITY;
  for (std::size_t k = 0; k < column_top.size(); ++k)
    if ((usable[k] || !any_usable) && std::isfinite(column_top[k])) {
      if (column_top[k] < out.level) {
        out.level = column_top[k];
        out.level_x = start + (static_cast<double>(k / static_cast<std::size_t>(n)) + 0.5) * w;
        out.level_y = start + (static_cast<double>(k % static_cast<std::size_t>(n)) + 0.5) * w;
      }
      ++out.columns;
    }
  if (!std::isfinite(out.level)) {  // container narrower than a column: the whole bed is one column
    out.columns = 1;
    out.level = std::isfinite(highest) ? highest : 0.0;
  }
  const double bed_top = out.level - max_radius;

  // Slow cells: their own level over polar patches.
  for (std::size_t k = 0; k < cells.size(); ++k) {
    CellLevel& cl = out.cells[k];
    cl.level = out.level;
    cl.top = bed_top;
    if (!slow[k]) continue;
    const Patches patches(cells[k], w);
    std::vector<double> patch_top(static_cast<std::size_t>(patches.count()), -INFINITY);
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(packing.size()); ++i) {
      if (home[static_cast<std::size_t>(i)] != static_cast<int>(k)) continue;
      double& t = patch_top[static_cast<std::size_t>(patches.patch_of(packing.centres(0, i), packing.centres(1, i)))];
      t = std::max(t, top_of(packing, i));
    }
    cl.level = INFINITY;
    for (double t : patch_top)
      if (std::isfinite(t)) cl.level = std::min(cl.level, t);
    if (!std::isfinite(cl.level)) cl.level = 0.0;  // nothing entered the cell
    cl.top = cl.level - std::min(max_radius, cells[k].max_radius);
    cl.under_filled = cl.top < bed_top;
  }
  return out;
}

}  // namespace packbed::porosity
