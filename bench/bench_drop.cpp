// Drop-and-roll speed: system b with 7 inserts (~40,000 polydisperse spheres in the paper's 120 mm
// cylinder), and time per sphere from 1e3 to 1e6 monodisperse spheres in one container.
// Prints a table: N, seconds, microseconds per sphere, events per sphere, peak RSS, and a fingerprint
// of the packing (identical fingerprints = bit-identical packings).
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "core/presets.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "core/size_distribution.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

// The paper's system b as shipped (data/presets/b.toml) with `inserts` tubes: 40,000 spheres.
Scene system_b(int inserts) { return resolve(preset_scene("b", inserts, std::nullopt)); }

// n monodisperse 3 mm spheres (system a without inserts) in a cylinder of the given diameter, tall
// enough for any bed.
Scene monodisperse(double diameter, std::int64_t n) {
  Scene s = preset_scene("a", 0, std::nullopt);
  s.container.diameter = diameter;
  s.container.height = 10.0;
  s.amount = ParticleAmount{};
  s.amount.count = n;
  return resolve(s);
}

// FNV-1a over the bytes of the centres and radii: a speed change that alters the packing shows here.
unsigned long long fingerprint(const Packing& p) {
  unsigned long long h = 1469598103934665603ULL;
  auto mix = [&](const double* v, Eigen::Index n) {
    const auto* b = reinterpret_cast<const unsigned char*>(v);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  mix(p.centres.data(), p.centres.size());
  mix(p.radii.data(), p.radii.size());
  return h;
}

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

// Runs one packing and prints its row: wall and CPU seconds (the machine is shared, CPU time is
// the fairer figure), microseconds of CPU per sphere, events per sphere, re-drops, peak RSS.
void run(const char* name, const Scene& s) {
  const std::vector<double> radii = draw_radii(s);
  const double c0 = cpu_s();
  const DropResult r = drop_pack(s, radii);
  const double cpu = cpu_s() - c0;
  const auto n = static_cast<double>(radii.size());
  std::printf("%-26s %9lld %8.3f %8.3f %9.2f %7.2f %7lld %6lld %8.1f  %016llx\n", name,
              static_cast<long long>(radii.size()), r.stats.pack_s, cpu, 1e6 * cpu / n,
              static_cast<double>(r.stats.events) / n, static_cast<long long>(r.stats.redrops),
              static_cast<long long>(r.stats.abandoned), peak_rss_mb(),
              fingerprint(r.packing));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t n_max = argc > 1 ? std::atoll(argv[1]) : 1000000;
  std::printf("%-26s %9s %8s %8s %9s %7s %7s %6s %8s  %-16s\n", "case", "N", "wall[s]", "cpu[s]",
              "us/sphere", "ev/sph", "redrops", "aband", "RSS[MB]", "fingerprint");
  run("system b, 7 inserts", system_b(7));
  run("system b, no inserts", system_b(0));
  // Self-similar beds: monodisperse 3 mm, container diameter ~ N^(1/3) so the bed is about as
  // tall as it is wide at every N.
  for (std::int64_t n = 1000; n <= n_max; n *= 10)
    run("mono, bed height ~ D", monodisperse(std::cbrt(n * 27e-9 / (1.5 * 0.58)), n));
  // One container (the paper's 120 mm), ever taller beds.
  for (std::int64_t n = 10000; n <= n_max; n *= 10) run("mono, D = 120 mm", monodisperse(0.120, n));
  return 0;
}
