#pragma once
// Export of a scene as a LIGGGHTS 3.8 input deck (the paper's engine), so that large beds can be run
// on a cluster with MPI and cross-checked against packbed's own DEM. Writes into `dir`:
//   in.packbed          the deck: granular atoms, hertz/history pair and wall models, materials with
//                       two atom types (1 particles, 2 walls) so wall friction/restitution differ,
//                       primitive walls for the floor, outer wall and full-height volume-less tubes,
//                       mesh/surface STL walls for plates, thick or short tubes, insertion cells (see
//                       LiggghtsInsertion), pouring (insert/pack cloud or insert/rate/region rain),
//                       a settling loop on kinetic energy, and `packing.dump` (id type x y z radius).
//   *.stl               one ASCII STL per meshed wall.
// The same container (geometry's build_walls: outer face, tube faces, plate ends), slab, time step,
// skin and contact-law choices as dem_pack (limitForce on).
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace packbed {

// How the deck keeps inserted spheres clear of the walls. per_size: one insertion per size class,
// each into cells shrunk by that class's radius, as packbed's packers insert (small spheres may start
// closer to a wall than large ones); needs a rain pour. largest: the whole pool into cells shrunk by
// the largest radius (the decks before 2026-12-15), so no sphere starts nearer a wall than r_max.
enum class LiggghtsInsertion { per_size, largest };
// per_size for a rain, largest for a cloud (insert/pack counts every sphere in its region).
LiggghtsInsertion default_liggghts_insertion(const Scene& scene);

// Throws std::runtime_error if `dir` cannot be written, InputError on --insertion for per_size with a
// cloud. Returns nothing; the deck is `dir`/in.packbed. Its random seeds follow from scene.seed.
void write_liggghts_deck(const Scene& scene, const std::vector<double>& radii, const std::string& dir,
                         LiggghtsInsertion insertion);
// With default_liggghts_insertion(scene).
void write_liggghts_deck(const Scene& scene, const std::vector<double>& radii, const std::string& dir);

}  // namespace packbed
