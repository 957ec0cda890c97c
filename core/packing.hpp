#pragma once
// A packing: sphere centres and radii, the hand-over between packers, porosity and file I/O.
#include <Eigen/Core>
#include <cstddef>

namespace packbed {

struct Packing {
  Eigen::Matrix3Xd centres;  // one column per sphere [m]
  Eigen::VectorXd radii;     // [m]
  std::size_t size() const { return static_cast<std::size_t>(radii.size()); }
};

}  // namespace packbed
