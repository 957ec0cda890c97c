#pragma once
#include <Eigen/Core>

namespace packbed {
using Vec3 = Eigen::Vector3d;
}  // namespace packbed
