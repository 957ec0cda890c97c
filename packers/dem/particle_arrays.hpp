#pragma once
// Particle state as structure of arrays (one Eigen column per sphere), allocated once for the whole
// pool so that inserting particles never reallocates; only the first `count` columns are live.
#include <Eigen/Core>
#include <cstdint>

namespace packbed::dem {

struct ParticleArrays {
  Eigen::Matrix3Xd position, velocity, angular_velocity, force, torque;
  Eigen::VectorXd radius, mass, inv_mass, inv_inertia;
  int count = 0;

  void reserve(int capacity) {
    position.setZero(3, capacity);
    velocity.setZero(3, capacity);
    angular_velocity.setZero(3, capacity);
    force.setZero(3, capacity);
    torque.setZero(3, capacity);
    radius.setZero(capacity);
    mass.setZero(capacity);
    inv_mass.setZero(capacity);
    inv_inertia.setZero(capacity);
    count = 0;
  }
  int capacity() const { return static_cast<int>(radius.size()); }
};

}  // namespace packbed::dem
