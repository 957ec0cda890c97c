#include "porosity/sphere_locator.hpp"

#include <algorithm>
#include <cmath>

namespace packbed::porosity {

SphereLocator::SphereLocator(const Packing& packing, const std::vector<std::int32_t>& ids_in) : packing_(packing) {
  std::vector<std::int32_t> ids = ids_in;
  if (ids.empty())
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i) ids.push_back(i);
  if (ids.empty()) {
    start_.assign(2, 0);
    return;
  }
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  double r_min = INFINITY;
  for (std::int32_t i : ids) {
    const double r = packing.radii[i];
    lo = lo.cwiseMin(packing.centres.col(i) - Vec3::Constant(r));
    hi = hi.cwiseMax(packing.centres.col(i) + Vec3::Constant(r));
    r_min = std::min(r_min, r);
  }
  lo_ = lo;
  const double cell = std::max(r_min, 1e-12);
  inv_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) * inv_)));
  const std::size_t total = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  std::vector<std::int64_t> count(total + 1, 0);
  // Two passes (count, fill) over the cells each sphere's bounding box covers, keeping only cells
  // the sphere actually reaches.
  auto visit = [&](std::int32_t i, auto&& f) {
    const Vec3 c = packing.centres.col(i);
    const double r = packing.radii[i];
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = std::clamp(static_cast<int>(std::floor((c[k] - r - lo_[k]) * inv_)), 0, n_[k] - 1);
      b[k] = std::clamp(static_cast<int>(std::floor((c[k] + r - lo_[k]) * inv_)), 0, n_[k] - 1);
    }
    for (int l = a[2]; l <= b[2]; ++l)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int q = a[0]; q <= b[0]; ++q) {
          // Distance from the centre to the cell box.
          double d2 = 0.0;
          const int idx[3] = {q, j, l};
          for (int k = 0; k < 3; ++k) {
            const double c0 = lo_[k] + idx[k] / inv_, c1 = c0 + 1 / inv_;
            const double e = c[k] < c0 ? c0 - c[k] : (c[k] > c1 ? c[k] - c1 : 0.0);
            d2 += e * e;
          }
          if (d2 <= r * r) f((static_cast<std::size_t>(l) * n_[1] + j) * n_[0] + q);
        }
  };
  for (std::int32_t i : ids) visit(i, [&](std::size_t f) { ++count[f + 1]; });
  for (std::size_t f = 0; f < total; ++f) count[f + 1] += count[f];
  start_ = count;
  ids_.resize(static_cast<std::size_t>(start_[total]));
  std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
  for (std::int32_t i : ids) visit(i, [&](std::size_t f) { ids_[static_cast<std::size_t>(fill[f]++)] = i; });
}

bool SphereLocator::inside_any(double x, double y, double z) const {
  if (ids_.empty()) return false;
  const double p[3] = {x, y, z};
  int idx[3];
  for (int k = 0; k < 3; ++k) {
    const int v = static_cast<int>(std::floor((p[k] - lo_[k]) * inv_));
    if (v < 0 || v >= n_[k]) return false;
    idx[k] = v;
  }
  const std::size_t f = (static_cast<std::size_t>(idx[2]) * n_[1] + idx[1]) * n_[0] + idx[0];
  for (std::int64_t s = start_[f]; s < start_[f + 1]; ++s) {
    const std::int32_t i = ids_[static_cast<std::size_t>(s)];
    const double dx = x - packing_.centres(0, i), dy = y - packing_.centres(1, i), dz = z - packing_.centres(2, i);
    const double r = packing_.radii[i];
    if (dx * dx + dy * dy + dz * dz < r * r) return true;
  }
  return false;
}

}  // namespace packbed::porosity
