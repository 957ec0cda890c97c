#pragma once
// Test scenes go through resolve(), as production scenes do; a fixture that knows the equidistant
// rule by hand (tube k at (2k-1)D'/2 with D' = D/(2n+1), plates at 2 pi k / m) passes its scene
// here, which resolves it without the hand values and checks that resolve found the same ones: the
// tests exercise what production runs and still check the rule independently.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "core/scene.hpp"
#include "packers/resolve/scene_resolution.hpp"

namespace packbed::test {

inline Scene resolve_checked(const Scene& by_hand) {
  Scene raw = by_hand;
  raw.inserts.radii.clear();
  raw.plates.angles.clear();
  Scene s = resolve(raw);
  auto differs = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return true;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (std::abs(a[k] - b[k]) > 1e-12) return true;
    return false;
  };
  if (differs(s.inserts.radii, by_hand.inserts.radii))
    throw std::logic_error("resolve placed the tubes elsewhere than the hand rule of the fixture");
  if (differs(s.plates.angles, by_hand.plates.angles))
    throw std::logic_error("resolve placed the plates elsewhere than the hand rule of the fixture");
  return s;
}

}  // namespace packbed::test
