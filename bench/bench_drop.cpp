// Drop-and-roll speed: system b with 7 inserts (~40,000 polydisperse spheres in the paper's 120 mm
// cylinder), and time per sphere from 1e3 to 1e6 monodisperse spheres in one container.
// Prints a table: N, seconds, microseconds per sphere, events per sphere, peak RSS.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "core/scene.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

Scene paper_scene(int tubes, double height) {
  Scene s;
  s.container.diameter = 0.120;
  s.container.height = height;
  s.inserts.count = tubes;
  s.inserts.height = height;
  const double Dp = s.container.diameter / (2 * tubes + 1);
  for (int k = 1; k <= tubes; ++k) s.inserts.radii.push_back((2 * k - 1) * Dp / 2);
  s.seed = 1;
  return s;
}

std::vector<double> polydisperse(std::int64_t n, std::uint64_t seed) {
  const double d[5] = {2.5e-3, 2.75e-3, 3.0e-3, 3.25e-3, 3.5e-3};
  const double w[5] = {0.1, 0.2, 0.4, 0.2, 0.1};
  double nf[5], sum = 0;
  for (int k = 0; k < 5; ++k) sum += nf[k] = w[k] / (d[k] * d[k] * d[k]);
  Rng rng(seed);
  std::vector<double> radii;
  for (std::int64_t i = 0; i < n; ++i) {
    double u = rng.uniform() * sum;
    int k = 0;
    while (k < 4 && u > nf[k]) u -= nf[k++];
    radii.push_back(d[k] / 2);
  }
  return radii;
}

void row(const char* name, std::int64_t n, const DropResult& r) {
  std::printf("%-28s %9lld %9.3f %9.2f %8.2f %8lld %6lld %9.1f\n", name, static_cast<long long>(n),
              r.stats.pack_s, 1e6 * r.stats.pack_s / n, static_cast<double>(r.stats.events) / n,
              static_cast<long long>(r.stats.redrops), static_cast<long long>(r.stats.abandoned),
              peak_rss_mb());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t n_max = argc > 1 ? std::atoll(argv[1]) : 1000000;
  std::printf("%-28s %9s %9s %9s %8s %8s %6s %9s\n", "case", "N", "seconds", "us/sphere",
              "ev/sph", "redrops", "aband", "RSS[MB]");
  {
    const std::int64_t n = 40000;
    const Scene s = paper_scene(7, 0.5);
    row("system b, 7 inserts", n, drop_pack(s, polydisperse(n, 3)));
  }
  {
    const std::int64_t n = 40000;
    const Scene s = paper_scene(0, 0.5);
    row("system b, no inserts", n, drop_pack(s, polydisperse(n, 3)));
  }
  // Scaling: monodisperse 3 mm in a 240 mm cylinder (the 1e6 bed is about 0.5 m tall).
  for (std::int64_t n = 1000; n <= n_max; n *= 10) {
    Scene s = paper_scene(0, 3.0);
    s.container.diameter = 0.240;
    row("mono 3 mm, D = 240 mm", n, drop_pack(s, std::vector<double>(static_cast<std::size_t>(n), 1.5e-3)));
  }
  return 0;
}
