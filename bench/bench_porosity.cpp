// Porosity layer benchmark. Figures go to bench/README.md ("## porosity").
// 1. A poured bed: the paper's system b (3 inserts, 40,000 polydisperse spheres) packed by drop; the
//    report stage by stage (tables only; + profile, the default report without structure; +
//    structure; + Laguerre), best of 3.
// 2. 40,000 spheres by random sequential addition in the 120 mm cylinder (with and without walls):
//    the same stages, and Monte Carlo with 10^7 points.
// 3. Scaling: a jittered lattice of 2e4, 1e5 and 1e6 spheres in a tall 120 mm column, each stage.
#include <omp.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "core/presets.hpp"
#include "core/rng.hpp"
#include "core/size_distribution.hpp"
#include "core/scene.hpp"
#include "packers/resolve/scene_resolution.hpp"
#include "core/scene_resolve.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/region_cells.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/analysis.hpp"
#include "porosity/cell_index.hpp"
#include "porosity/monte_carlo.hpp"
#include "porosity/sphere_locator.hpp"
#include "packers/drop/drop_packer.hpp"

using namespace packbed;

namespace {

// Process CPU time (all threads): on a shared, loaded machine wall time / threads overstates nothing
// and CPU time / threads is what an idle machine would show.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Scene bench_scene(int tubes, int plates, double t) {
  Scene s;
  s.container.diameter = 0.12;
  s.container.height = 0.3;
  s.inserts.count = tubes;
  s.inserts.thickness = t;
  s.inserts.height = 0.3;
  s.inserts.radii = equidistant_radii(0.12, tubes);
  s.plates.count = plates;
  s.plates.thickness = t;
  s.plates.height = 0.3;
  for (int k = 0; k < plates; ++k) s.plates.angles.push_back(2 * M_PI * k / plates);
  s.sizes.classes = {{3e-3, 1.0}};
  return s;
}

// Random sequential addition of 1.5 mm spheres, filled bottom-up in 5 mm layers so the bed has a
// roughly flat top (packing fraction ~0.3: looser than a poured bed, but the same work per sphere).
Packing rsa(const Scene& scene, int count, std::uint64_t seed) {
  const double r = 1.5e-3;
  const WallSet walls = build_walls(scene);
  const double R = walls.radius;
  CellGrid grid(Vec3(-R, -R, 0), Vec3(R, R, 0.3), 2 * r);
  std::vector<Vec3> xs;
  Rng rng(seed);
  double layer_top = 0.005;
  int misses = 0;
  while (static_cast<int>(xs.size()) < count) {
    double x, y;
    rng.in_disk(R - r, x, y);
    const Vec3 p(x, y, rng.uniform(r, layer_top));
    bool ok = admits(walls, p, r);
    if (ok)
      grid.for_each_candidate(p, 2 * r, [&](std::int32_t j) {
        if ((xs[static_cast<std::size_t>(j)] - p).squaredNorm() < 4 * r * r) ok = false;
      });
    if (!ok) {
      if (++misses > 3000) {  // layer saturated: open the next one
        layer_top += 0.005;
        misses = 0;
      }
      continue;
    }
    misses = 0;
    grid.insert(static_cast<std::int32_t>(xs.size()), p);
    xs.push_back(p);
  }
  Packing pk;
  pk.centres.resize(3, count);
  pk.radii = Eigen::VectorXd::Constant(count, r);
  for (int i = 0; i < count; ++i) pk.centres.col(i) = xs[static_cast<std::size_t>(i)];
  return pk;
}

// Best-of-3 wall time of one analysis; `cpu`: the CPU time (all threads) of that run.
double timed(const Packing& p, const Scene& scene, const AnalysisOptions& o, AnalysisReport& r, int repeats, double* cpu = nullptr) {
  double best = 1e9;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    r = analyse(p, scene, o);
    const double wall = seconds_since(t0);
    if (wall < best && cpu) *cpu = cpu_seconds() - c0;
    best = std::min(best, wall);
  }
  return best;
}

// The stages in the order a caller adds them: tables only, + profile (the full report without
// structure and Laguerre), + structure, + Laguerre.
void stages(const Packing& p, const Scene& scene, int repeats) {
  AnalysisReport r;
  AnalysisOptions o = table_analysis();
  double tables_cpu = 0.0, report_cpu = 0.0;
  const double tables = timed(p, scene, o, r, repeats, &tables_cpu);
  o.profile = true;
  const double report = timed(p, scene, o, r, repeats, &report_cpu);
  std::printf("  tables only (sweep, calibrate): %.3f s (CPU %.3f s); + profile (report without structure): %.3f s "
              "(CPU %.3f s)  bulk %.4f +- %.4f, %zu cells, %zu-point profile, level %.1f mm\n",
              tables, tables_cpu, report, report_cpu, r.bulk_mean, r.bulk_std, r.cells.size(), r.profile.size(), r.level * 1e3);
  o.structure = true;
  const double structure = timed(p, scene, o, r, repeats);
  std::printf("  + structure (RDF, q4/q6, coordination): %.3f s  q6 %.3f crystal %.3f\n", structure,
              r.structure->q6_mean, r.structure->crystal_fraction);
  o.laguerre = true;
  const double laguerre = timed(p, scene, o, r, 1);
  std::printf("  + Laguerre tessellation (the default report): %.3f s  local packing fraction %.4f (interior %.4f), "
              "%lld of %lld cells clipped\n",
              laguerre, r.structure->local_packing_fraction_mean, r.structure->local_packing_fraction_interior_mean,
              static_cast<long long>(r.structure->laguerre_clipped), static_cast<long long>(r.structure->laguerre_cells));
}

void poured_bed(int threads) {
  omp_set_num_threads(threads);
  const Scene scene = resolve(preset_scene("b", 3, std::nullopt));
  const auto t0 = std::chrono::steady_clock::now();
  const DropResult bed = drop_pack(scene, draw_radii(scene));
  std::printf("system b, 3 inserts: %zu spheres packed by drop in %.2f s, %d threads\n", bed.packing.size(),
              seconds_since(t0), threads);
  stages(bed.packing, scene, 3);
}

// A simple-cubic lattice 4 mm apart with every 3 mm sphere displaced by up to 0.45 mm along each
// axis: no overlaps, and random enough that the tessellation meets no degenerate (cospherical) points.
Packing lattice(int count, double R) {
  const double a = 4e-3, r = 1.5e-3, jitter = 0.45e-3;
  Rng rng(5);
  Packing pk;
  pk.centres.resize(3, count);
  pk.radii = Eigen::VectorXd::Constant(count, r);
  const int across = static_cast<int>(2 * (R - a / 2) / a);
  int placed = 0;
  for (int layer = 0; placed < count; ++layer)
    for (int i = 0; i <= across && placed < count; ++i)
      for (int j = 0; j <= across && placed < count; ++j) {
        const double x = -R + a / 2 + i * a + rng.uniform(-jitter, jitter);
        const double y = -R + a / 2 + j * a + rng.uniform(-jitter, jitter);
        if (std::hypot(x, y) > R - r) continue;
        pk.centres.col(placed++) = Vec3(x, y, a / 2 + layer * a + rng.uniform(-jitter, jitter));
      }
  return pk;
}

void scaling(int threads) {
  omp_set_num_threads(threads);
  std::printf("scaling: jittered lattice in a 120 mm column, %d threads\n", threads);
  // 1e6 spheres stand 5.6 m high.
  for (int count : {20000, 100000, 1000000}) {
    Scene scene = bench_scene(0, 0, 0.0);
    scene.container.height = 6.0;
    const Packing p = lattice(count, outer_face_radius(scene));
    std::printf(" %d spheres:\n", count);
    stages(p, scene, 1);
  }
}

void run(const char* label, Scene scene, int threads) {
  omp_set_num_threads(threads);
  const auto t_gen = std::chrono::steady_clock::now();
  const Packing p = rsa(scene, 40000, 42);
  std::printf("%s: %zu spheres generated in %.2f s\n", label, p.size(), seconds_since(t_gen));
  scene.analysis.window_count = 5;
  scene.analysis.window_height = 0.03;
  scene.analysis.profile_bin = outer_face_radius(scene) / 400;
  stages(p, scene, 3);
  AnalysisReport r;
  r = analyse(p, scene, table_analysis());
  // Monte Carlo: 10^7 points in one 30 mm window.
  std::vector<std::int32_t> all;
  const porosity::SphereLocator locator(p, all);
  const porosity::CellIndex index(region_cells(scene));
  const WallSet walls = build_walls(scene);
  porosity::FreeSpace in_free;
  in_free.contains = [&](double x, double y) { return index.locate(x, y) >= 0; };
  in_free.boundary_distance = [&](double x, double y) {
    double dist = INFINITY;
    for (const Wall& wall : walls.walls)
      if (!std::holds_alternative<Floor>(wall)) dist = std::min(dist, std::fabs(signed_distance(wall, Vec3(x, y, 0.05))));
    return dist;
  };
  const PorosityWindow& w = r.windows[2];
  auto t2 = std::chrono::steady_clock::now();
  const double c2 = cpu_seconds();
  const auto mc = porosity::monte_carlo_porosity(locator, in_free, outer_face_radius(scene), w.z_min, w.z_max, 10'000'000, 7);
  std::printf("  Monte Carlo 1e7 points, %d threads: %.3f s wall, %.3f s CPU  eps %.5f +- %.5f (exact %.5f)\n", threads,
              seconds_since(t2), cpu_seconds() - c2, mc.porosity, mc.standard_error, w.exact_porosity);
}

}  // namespace

int main(int argc, char** argv) {
  const bool with_scaling = argc > 1 && std::string(argv[1]) == "--scaling";
  poured_bed(1);
  poured_bed(2);
  run("120 mm, no inserts", bench_scene(0, 0, 0.0), 2);
  run("120 mm, 3 tubes x 8 plates, 1 mm walls", bench_scene(3, 8, 1e-3), 2);
  if (with_scaling) scaling(2);
  return 0;
}
