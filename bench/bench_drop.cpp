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

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

// Runs one packing and prints its row: wall and CPU seconds (the machine is shared, CPU time is
// the fairer figure), microseconds of CPU per sphere, events per sphere, re-drops, peak RSS.
void run(const char* name, const Scene& s, const std::vector<double>& radii) {
  const double c0 = cpu_s();
  const DropResult r = drop_pack(s, radii);
  const double cpu = cpu_s() - c0;
  const auto n = static_cast<double>(radii.size());
  std::printf("%-26s %9lld %8.3f %8.3f %9.2f %7.2f %7lld %6lld %8.1f\n", name,
              static_cast<long long>(radii.size()), r.stats.pack_s, cpu, 1e6 * cpu / n,
              static_cast<double>(r.stats.events) / n, static_cast<long long>(r.stats.redrops),
              static_cast<long long>(r.stats.abandoned), peak_rss_mb());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t n_max = argc > 1 ? std::atoll(argv[1]) : 1000000;
  std::printf("%-26s %9s %8s %8s %9s %7s %7s %6s %8s\n", "case", "N", "wall[s]", "cpu[s]",
              "us/sphere", "ev/sph", "redrops", "aband", "RSS[MB]");
  for (int tubes : {7, 0}) {
    const Scene s = paper_scene(tubes, 0.5);
    run(tubes ? "system b, 7 inserts" : "system b, no inserts", s, polydisperse(40000, 3));
  }
  // Self-similar beds: monodisperse 3 mm, container diameter ~ N^(1/3) so the bed is about as
  // tall as it is wide at every N.
  for (std::int64_t n = 1000; n <= n_max; n *= 10) {
    Scene s = paper_scene(0, 10.0);
    s.container.diameter = std::cbrt(n * 27e-9 / (1.5 * 0.58));
    run("mono, bed height ~ D", s, std::vector<double>(static_cast<std::size_t>(n), 1.5e-3));
  }
  // One container (the paper's 120 mm), ever taller beds.
  for (std::int64_t n = 10000; n <= n_max; n *= 10) {
    const Scene s = paper_scene(0, 10.0);
    run("mono, D = 120 mm", s, std::vector<double>(static_cast<std::size_t>(n), 1.5e-3));
  }
  return 0;
}
