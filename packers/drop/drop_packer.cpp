#include "packers/drop/drop_packer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "core/rng.hpp"
#include "core/wall_clock.hpp"
#include "geometry/scene_plan.hpp"
#include "geometry/wall_set.hpp"
#include "packers/drop/deposition.hpp"
#include "packers/drop/entry_sampler.hpp"

namespace packbed {
namespace drop {

DropResult pack(const Scene& scene, const std::vector<double>& radii, const Progress& progress,
                bool reference_queue) {
  const auto t0 = std::chrono::steady_clock::now();
  DropResult result;
  DropStats& stats = result.stats;
  WallSet walls = build_walls(scene);
  const double R = walls.radius;
  double r_max = 0;
  for (double r : radii) r_max = std::max(r_max, r);
  if (radii.empty()) {
    result.packing.centres.resize(3, 0);
    result.packing.radii.resize(0);
    return result;
  }
  // Grid height: the scene plan's expected bed (an upper estimate; spheres above it share the top
  // layer of cells, which costs time, never correctness) and two diameters for the surface.
  const double z_extent = std::max(plan_scene(scene).expected_bed_height + 4 * r_max, 8 * r_max);

  Deposition bed(walls, r_max, z_extent, scene.drop, reference_queue);
  EntrySampler entries(bed, R);
  Rng rng(scene.seed * 0x9E3779B97F4A7C15ULL + 0xD1B54A32D192ED03ULL);
  const auto total = static_cast<std::int64_t>(radii.size());

  for (std::int64_t i = 0; i < total; ++i) {
    const double r = radii[static_cast<std::size_t>(i)];
    bool placed = false;
    for (int attempt = 0; attempt <= scene.drop.max_redrops && !placed; ++attempt) {
      double x, y;
      if (!entries.draw(r, rng, x, y)) {
        std::ostringstream s;
        s << "no admissible entry position for a sphere of diameter " << 2 * r
          << " m anywhere in the scene (walls leave no gap that wide)";
        throw InputError("particles", s.str());
      }
      const Vec3 start(x, y, bed.release_height(x, y, r));
      const Placement p = bed.settle(start, r, rng);
      stats.events += p.events;
      stats.max_events_one_sphere = std::max<std::int64_t>(stats.max_events_one_sphere, p.events);
      if (p.rested) {
        bed.add(p.centre, r);
        placed = true;
      } else {
        ++stats.redrops;
      }
    }
    if (placed) ++stats.placed; else ++stats.abandoned;
    if (progress && (i % 1000 == 999 || i + 1 == total)) progress(i + 1, total);
    if (scene.amount.fill_height && (stats.placed % 64 == 0) &&
        bed.bed_level() >= *scene.amount.fill_height) {
      stats.reached_fill_height = true;
      break;
    }
  }

  const auto n = static_cast<Eigen::Index>(bed.centres().size());
  result.packing.centres.resize(3, n);
  result.packing.radii.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    result.packing.centres.col(k) = bed.centres()[static_cast<std::size_t>(k)];
    result.packing.radii[k] = bed.radii()[static_cast<std::size_t>(k)];
  }
  stats.pack_s = seconds_since(t0);
  return result;
}

}  // namespace drop

DropResult drop_pack(const Scene& scene, const std::vector<double>& radii, const Progress& progress) {
  return drop::pack(scene, radii, progress, false);
}

}  // namespace packbed
