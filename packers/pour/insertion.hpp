#pragma once
// Inserting spheres without overlap: random positions in a slab of the container (the disk shrunk by
// each sphere's radius, z in [z_min + r, z_max - r]), accepted when the walls admit the sphere and it
// overlaps no sphere already present. Used for both pouring protocols: a steady rain (a batch every
// time the previous batch has fallen through the slab) and a cloud (the whole pool at once).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "core/scene.hpp"
#include "core/vec.hpp"
#include "geometry/wall_set.hpp"

namespace packbed::pour {

struct InsertionSlab {
  double z_min = 0.0, z_max = 0.0;  // [m]
};

// The slab of a scene: the one it gives (dem.insertion_z_max > 0; resolve() places the rain slab
// above the expected bed, rain_slab.hpp), else, for a cloud, one from dem.insertion_z_min up,
// tall enough to hold the pool at packing fraction 0.15 over the outer wall's disk (at least 4 r_max).
// A rain pour without a slab is an InputError on dem.insertion_z_max (the scene was not resolved).
InsertionSlab insertion_slab(const Scene& scene, const std::vector<double>& radii);
// 0.15 rather than RSA's easy 0.25: LIGGGHTS' insert/pack then places the whole pool as well.
inline constexpr double kCloudPackingFraction = 0.15;

// Steady rain: the time between batches, i.e. the time a sphere released at the top of the slab with
// the scene's initial downward speed takes to fall through it. The packers insert, at the start of
// batch k (k = 0, 1, ...), up to insertion_rate x (k + 1) x that time spheres in all.
double rain_batch_time(const DemParameters& pour, const InsertionSlab& slab);

// How many spheres of a pool of `pool` the rain has inserted in all once batch k (0, 1, ...) of
// `batch_steps` steps of dt is in: insertion_rate x (k + 1) x batch_steps x dt, rounded up.
std::size_t rain_count_due(const DemParameters& pour, std::int64_t batch, std::int64_t batch_steps, double dt,
                           std::size_t pool);

// Places radii[first], radii[first+1], ... in order until one cannot be placed in `attempts` tries
// or `count` are placed (order kept, so the pool is consumed exactly as drawn). Existing spheres are
// the first n columns of x / radius. Returns the accepted centres.
std::vector<Vec3> place_spheres(const WallSet& walls, const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius,
                                int n, const std::vector<double>& radii, std::size_t first, std::size_t count,
                                const InsertionSlab& slab, Rng& rng, int attempts);

}  // namespace packbed::pour
