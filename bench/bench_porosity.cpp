// Porosity layer benchmark: 40,000 spheres in the paper's 120 mm cylinder (random sequential addition,
// non-overlapping), full exact report (5 windows, all cells, 400-point profile), structure, and
// Monte Carlo with 10^7 points. Prints wall times; figures go to bench/README.md ("## porosity").
#include <omp.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <vector>

#include "core/rng.hpp"
#include "core/scene.hpp"
#include "core/scene_resolve.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/region_cells.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/analysis.hpp"
#include "porosity/cell_index.hpp"
#include "porosity/monte_carlo.hpp"
#include "porosity/sphere_locator.hpp"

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

void run(const char* label, Scene scene, int threads) {
  omp_set_num_threads(threads);
  const auto t_gen = std::chrono::steady_clock::now();
  const Packing p = rsa(scene, 40000, 42);
  std::printf("%s: %zu spheres generated in %.2f s\n", label, p.size(), seconds_since(t_gen));
  scene.analysis.window_count = 5;
  scene.analysis.window_height = 0.03;
  scene.analysis.profile_bin = outer_face_radius(scene) / 400;
  AnalysisOptions o;  // the full report without structure and Laguerre: porosity, cells, profile
  o.structure = false;
  o.laguerre = false;
  AnalysisReport r;
  double best = 1e9, best_cpu = 1e9;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    r = analyse(p, scene, o);
    best = std::min(best, seconds_since(t0));
    best_cpu = std::min(best_cpu, cpu_seconds() - c0);
  }
  std::printf("  exact report (5 windows, %zu cells, %zu-point profile), %d threads: %.3f s wall (best of 3), %.3f s CPU  bulk %.4f +- %.4f level %.1f mm\n",
              r.cells.size(), r.profile.size(), threads, best, best_cpu, r.bulk_mean, r.bulk_std, r.level * 1e3);
  auto t1 = std::chrono::steady_clock::now();
  r = analyse(p, scene, table_analysis());
  std::printf("  tables only (sweep, calibrate: no profile): %.3f s\n", seconds_since(t1));
  o.structure = true;
  o.laguerre = false;
  t1 = std::chrono::steady_clock::now();
  r = analyse(p, scene, o);
  std::printf("  + structure (RDF, q4/q6, coordination): %.3f s  q6 %.3f crystal %.3f\n", seconds_since(t1),
              r.structure->q6_mean, r.structure->crystal_fraction);
  o.laguerre = true;
  t1 = std::chrono::steady_clock::now();
  r = analyse(p, scene, o);
  std::printf("  + Laguerre tessellation: %.3f s  local packing fraction %.4f (interior %.4f), %lld of %lld cells clipped\n",
              seconds_since(t1), r.structure->local_packing_fraction_mean, r.structure->local_packing_fraction_interior_mean,
              static_cast<long long>(r.structure->laguerre_clipped), static_cast<long long>(r.structure->laguerre_cells));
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

int main() {
  run("120 mm, no inserts", bench_scene(0, 0, 0.0), 2);
  run("120 mm, 3 tubes x 8 plates, 1 mm walls", bench_scene(3, 8, 1e-3), 2);
  return 0;
}
