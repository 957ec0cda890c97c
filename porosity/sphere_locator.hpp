#pragma once
// Point-in-spheres look-up for Monte Carlo sampling: a uniform grid whose every cell lists the spheres
// that overlap it (compressed rows), so a query point visits one cell and a handful of spheres.
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "core/vec.hpp"

namespace packbed::porosity {

class SphereLocator {
 public:
  // Only the spheres listed in `ids` (all when empty) are stored. Cell edge ~ the smallest radius.
  SphereLocator(const Packing& packing, const std::vector<std::int32_t>& ids);

  bool inside_any(double x, double y, double z) const;

 private:
  const Packing& packing_;
  Vec3 lo_ = Vec3::Zero();
  double inv_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::int64_t> start_;
  std::vector<std::int32_t> ids_;
};

}  // namespace packbed::porosity
