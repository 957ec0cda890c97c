#pragma once
// `packbed export stl`: the walls and the (treated) bed as STL solids for a CFD mesher, with the
// manifest stl.json. One file per solid: walls/NAME.stl for each wall surface (geometry/wall_mesh),
// particles.stl, and bridges.stl when there are bridges (closed cylinders overlapping the spheres:
// the mesher unites them, e.g. snappyHexMesh keeps only the fluid connected to its locationInMesh).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/output_dir.hpp"
#include "geometry/triangle_mesh.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/contact_treatment.hpp"

namespace packbed {

struct StlOptions {
  bool ascii = false;
  int sphere_subdivisions = 3;  // icosphere level: 20 x 4^n triangles per sphere (1280 at 3)
  int segments = 128;           // polygon sides of cylinders (walls); bridges use segments / 8, >= 8
};

// One solid as written.
struct StlSolid {
  std::string name, file, kind;  // kind: "wall solid", "wall patch", "particles", "bridges"
  std::string wall;              // the wall it meshes (walls only)
  std::size_t triangles = 0, bodies = 0;
  bool closed = false;
};

// The particles: each sphere an icosphere (vertices on the sphere) cut by its caps' planes; one
// sphere, from the unit icosphere, or all of them as one mesh.
TriangleMesh particle_body(const porosity::TreatedBed& bed, std::size_t i, const TriangleMesh& unit_sphere);
TriangleMesh particle_mesh(const porosity::TreatedBed& bed, int sphere_subdivisions);

// Writes every solid and stl.json into `out` (the caller commits); returns the manifest.
nlohmann::json write_stl_export(OutputDir& out, const WallSet& walls, const porosity::TreatedBed& bed,
                                const AnalysisReport& analysis, const StlOptions& options);

// Segments of a bridge cylinder for the wall segment count.
int bridge_segments(int segments);

}  // namespace packbed
