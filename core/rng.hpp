#pragma once
// Deterministic random numbers: the same seed gives the same stream on every platform, so the
// standard library's implementation-defined distributions are avoided.
#include <cmath>
#include <cstdint>
#include <random>

namespace packbed {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>(uniform() * n) % n; }
  // Uniform point in a disk of radius R centred on the axis.
  void in_disk(double R, double& x, double& y) {
    const double r = R * std::sqrt(uniform()), phi = 2 * M_PI * uniform();
    x = r * std::cos(phi);
    y = r * std::sin(phi);
  }
  std::uint64_t next() { return engine_(); }
  // The engine itself, for checkpoints (its stream operators save and restore the exact state).
  std::mt19937_64& engine() { return engine_; }
  const std::mt19937_64& engine() const { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace packbed
