#include "porosity/gauss_legendre.hpp"

#include <cmath>

namespace packbed::porosity {

template <int N>
MappedGauss<N>::MappedGauss() {
  for (int i = 0; i < N; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (N + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= N; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = N * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) break;
    }
    const double wx = 2.0 / ((1 - x * x) * dp * dp);
    const double t = 0.5 * (x + 1);  // node on [0, 1], weight wx / 2
    s[i] = 0.5 * (1 - std::cos(M_PI * t));
    w[i] = 0.5 * wx * 0.5 * M_PI * std::sin(M_PI * t);
  }
}

const MappedGauss<24>& mapped_gauss_24() {
  static const MappedGauss<24> g;
  return g;
}
const MappedGauss<10>& mapped_gauss_10() {
  static const MappedGauss<10> g;
  return g;
}

}  // namespace packbed::porosity
