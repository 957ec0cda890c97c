#pragma once
// Gauss-Legendre nodes and weights on [0, 1] composed with the map s = (1 - cos(pi t)) / 2, whose
// zero derivative at both ends turns endpoint singularities of the kind x^(k/2) into analytic
// integrands. Computed once (Newton on the Legendre polynomial).
#include <array>

namespace packbed::porosity {

template <int N>
struct MappedGauss {
  std::array<double, N> s;  // nodes in (0, 1)
  std::array<double, N> w;  // weights, summing to 1 with ds
  MappedGauss();
};

const MappedGauss<24>& mapped_gauss_24();
const MappedGauss<10>& mapped_gauss_10();

}  // namespace packbed::porosity
