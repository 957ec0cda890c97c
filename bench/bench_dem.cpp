// DEM speed on the LIGGGHTS comparison scene: 3,500 glass spheres of 3.2 mm dropped at once (a cloud)
// into a 45 mm cylinder, dt = 5e-6 s. Prints microseconds per particle-step for each thread count.
//   bench_dem [physical_time_s=0.5] [threads=1,2] [dt=5e-6] [count=3500] [skin_m=0 (0 = 0.1 d)] [seed=1]
//   bench_dem deck DIR [physical_time_s=0.5] [dt=5e-6] [count=3500]
//       writes the LIGGGHTS 3.8 deck of the same scene (bench/liggghts/compare runs both).
// The packing of the first thread count is written to ./packbed_packing.csv (x,y,z,radius). The seed
// moves the insertion positions: the spread of the bed over seeds is what a porosity difference
// between two engines should be compared with.
// CPU time is printed beside wall time: on a shared machine wall time includes waiting for a core.
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <limits>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "packers/dem/dem_packer.hpp"
#include "packers/dem/liggghts_deck.hpp"

using namespace packbed;

namespace {
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
}  // namespace

Scene bench_scene(int count, double dt, double physical_time, double skin, std::uint64_t seed = 1) {
  Scene scene;
  scene.seed = seed;
  scene.name = "bench_dem_45mm";
  scene.container.diameter = 0.045;
  scene.container.height = 0.25;
  scene.sizes.classes = {{3.2e-3, 1.0}};
  scene.amount.count = count;
  scene.particle_material = Material{"glass", 1e8, 0.23, 2500};
  scene.wall_material = scene.particle_material;
  scene.particle_particle = ContactLaw{0.19, 0.93};
  scene.particle_wall = ContactLaw{0.19, 0.93};
  scene.dem.dt = dt;
  scene.dem.pouring = DemParameters::Pouring::cloud;
  // One explicit cloud slab for both engines: 3,500 spheres at packing fraction ~0.2 after LIGGGHTS'
  // region is shrunk by the radius (insert/pack then places them all).
  scene.dem.insertion_z_min = 0.0;
  scene.dem.insertion_z_max = 0.2 * count / 3500.0;
  scene.dem.max_time = physical_time;
  scene.dem.skin = skin;
  // Run the full physical time, the same work as the LIGGGHTS run: a threshold no pour goes below
  // (0 itself is refused since the scene checks made it a positive key).
  scene.dem.settle_kinetic_energy = std::numeric_limits<double>::denorm_min();
  return scene;
}

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "deck") {
    const double time = argc > 3 ? std::atof(argv[3]) : 0.5;
    const double dt = argc > 4 ? std::atof(argv[4]) : 5e-6;
    const int count = argc > 5 ? std::atoi(argv[5]) : 3500;
    const Scene scene = bench_scene(count, dt, time, 0.0);
    write_liggghts_deck(scene, std::vector<double>(count, 1.6e-3), argv[2]);
    std::printf("deck written to %s/in.packbed\n", argv[2]);
    return 0;
  }
  const double physical_time = argc > 1 ? std::atof(argv[1]) : 0.5;
  std::vector<int> thread_counts;
  {
    std::stringstream list(argc > 2 ? argv[2] : "1,2");
    std::string item;
    while (std::getline(list, item, ',')) thread_counts.push_back(std::atoi(item.c_str()));
  }
  const double dt = argc > 3 ? std::atof(argv[3]) : 5e-6;
  const int count = argc > 4 ? std::atoi(argv[4]) : 3500;
  // 0 = 0.1 d, the skin these benchmarks were measured with (a resolved scene gets 0.25 d).
  const double skin_arg = argc > 5 ? std::atof(argv[5]) : 0.0;
  const double skin = skin_arg > 0 ? skin_arg : 0.1 * 3.2e-3;
  const std::uint64_t seed = argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 1;

  const Scene scene = bench_scene(count, dt, physical_time, skin, seed);
  const std::vector<double> radii(count, 1.6e-3);

  std::printf("# bench_dem: %d spheres d = 3.2 mm, 45 mm cylinder, cloud, dt = %g s, %g s physical, seed %llu\n",
              count, dt, physical_time, static_cast<unsigned long long>(seed));
  std::printf("threads  steps  pack_s  us_per_particle_step  cpu_us_per_particle_step  ke_per_sphere_J  "
              "max_overlap_rel  final_overlap_rel\n");
  for (int t : thread_counts) {
    const double cpu0 = cpu_seconds();
    const DemResult r = dem_pack(scene, radii, t);
    const double cpu = cpu_seconds() - cpu0;
    const DemStats& s = r.stats;
    const double particle_steps = s.pack_s / s.per_particle_step_s;
    std::printf("%7d %6lld %7.2f %21.4f %25.4f %16.3e %16.4f %18.5f\n", t, static_cast<long long>(s.steps), s.pack_s,
                s.per_particle_step_s * 1e6, cpu / particle_steps * 1e6, s.final_kinetic_energy / s.inserted,
                s.max_overlap_rel, s.final_max_overlap_rel);
    for (const auto& w : s.warnings) std::printf("#   %s\n", w.c_str());
    if (t == thread_counts.front()) {
      std::FILE* f = std::fopen("packbed_packing.csv", "w");
      std::fprintf(f, "x,y,z,radius\n");
      for (std::size_t i = 0; i < r.packing.size(); ++i)
        std::fprintf(f, "%.9g,%.9g,%.9g,%.9g\n", r.packing.centres(0, i), r.packing.centres(1, i),
                     r.packing.centres(2, i), r.packing.radii[i]);
      std::fclose(f);
    }
    std::fflush(stdout);
  }
  return 0;
}
