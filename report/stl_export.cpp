#include "report/stl_export.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/convex_mesh.hpp"
#include "geometry/wall_mesh.hpp"
#include "report/stl_writer.hpp"

namespace packbed {
namespace {


nlohmann::json solid_json(const StlSolid& s) {
  nlohmann::json j{{"name", s.name}, {"file", s.file}, {"kind", s.kind}, {"triangles", s.triangles},
                   {"closed", s.closed}, {"bodies", s.bodies}};
  if (!s.wall.empty()) j["wall"] = s.wall;
  return j;
}

nlohmann::json effect_json(const porosity::TreatmentEffect& e) {
  nlohmann::json j{{"name", e.name}, {"parameter", e.parameter}, {"applied", e.applied},
                   {"volume_change_in_bed_span", e.volume_change}, {"porosity_change", e.porosity_change}};
  if (e.name == "caps") j["skipped_too_deep"] = e.skipped;
  if (e.name == "bridges")
    j["meshed_as"] = "separate closed cylinders centre to centre in the solid 'bridges', overlapping the "
                     "spheres: unite them with particles in the mesher";
  return j;
}

// Relative volume the inscribed icosphere misses: what the tessellation alone does to the solid.
double icosphere_volume_deficit(int subdivisions) {
  return 1 - enclosed_volume(unit_icosphere(subdivisions)) / (4.0 / 3.0 * M_PI);
}

}  // namespace

int bridge_segments(int segments) { return std::max(8, segments / 8); }

TriangleMesh particle_body(const porosity::TreatedBed& bed, std::size_t i, const TriangleMesh& unit_sphere) {
  const auto k = static_cast<Eigen::Index>(i);
  const TriangleMesh sphere = placed(unit_sphere, bed.spheres.centres.col(k), bed.spheres.radii[k]);
  return bed.cuts[i].empty() ? sphere : cut_by_planes(sphere, bed.cuts[i]);
}

TriangleMesh particle_mesh(const porosity::TreatedBed& bed, int sphere_subdivisions) {
  const TriangleMesh unit = unit_icosphere(sphere_subdivisions);
  TriangleMesh all;
  for (std::size_t i = 0; i < bed.spheres.size(); ++i) append(all, particle_body(bed, i, unit));
  return all;
}


nlohmann::json write_stl_export(OutputDir& out, const WallSet& walls, const porosity::TreatedBed& bed,
                                const AnalysisReport& analysis, const StlOptions& options) {
  std::vector<StlSolid> solids;
  for (const WallSurface& w : wall_surfaces(walls, options.segments)) {
    const std::string file = "walls/" + w.name + ".stl";
    write_stl(out.file(file), w.mesh, w.name, options.ascii);
    solids.push_back({w.name, file, w.closed ? "wall solid" : "wall patch", w.wall, w.mesh.size(), 1, w.closed});
  }
  // Sphere by sphere into the file: the bed is never one mesh in memory.
  const TriangleMesh unit = unit_icosphere(options.sphere_subdivisions);
  StlWriter particles(out.file("particles.stl"), "particles", options.ascii);
  for (std::size_t i = 0; i < bed.spheres.size(); ++i) particles.add(particle_body(bed, i, unit));
  particles.finish();
  solids.push_back({"particles", "particles.stl", "particles", "", particles.triangles(), bed.spheres.size(), true});
  if (!bed.bridges.empty()) {
    StlWriter bridges(out.file("bridges.stl"), "bridges", options.ascii);
    for (const porosity::Bridge& b : bed.bridges)
      bridges.add(cylinder_between(b.a, b.b, b.radius, bridge_segments(options.segments)));
    bridges.finish();
    solids.push_back({"bridges", "bridges.stl", "bridges", "", bridges.triangles(), bed.bridges.size(), true});
  }

  nlohmann::json manifest;
  manifest["format"] = options.ascii ? "ascii" : "binary";
  manifest["units"] = "m";
  manifest["particles"] = bed.spheres.size();
  manifest["resolution"] = {{"sphere_subdivisions", options.sphere_subdivisions},
                            {"triangles_per_sphere", icosphere_triangles(options.sphere_subdivisions)},
                            {"sphere_volume_deficit", icosphere_volume_deficit(options.sphere_subdivisions)},
                            {"segments", options.segments},
                            {"bridge_segments", bridge_segments(options.segments)}};
  manifest["solids"] = nlohmann::json::array();
  for (const StlSolid& s : solids) manifest["solids"].push_back(solid_json(s));
  nlohmann::json effects = nlohmann::json::array();
  for (const porosity::TreatmentEffect& e : bed.effects) effects.push_back(effect_json(e));
  manifest["treatment"] = effects;
  manifest["porosity"] = {{"bed", bed.porosity}, {"treated", bed.treated_porosity}, {"method", analysis.method},
                          {"bed_z_min", analysis.bed_z_min}, {"bed_z_max", analysis.bed_z_max},
                          {"span_sphere_volume", bed.span_sphere_volume}};
  manifest["notes"] = {
      "binary STL has no solid names: one file per solid, named after it; ASCII files carry 'solid NAME'",
      "outer, floor and top are open patches that together close the fluid domain",
      "volume-less tubes and plates are open zero-thickness sheets (baffles); thick walls are closed solids",
      "porosity changes are analytic volumes over the analysis' bed span, relative to the bed's porosity; "
      "the tessellation's own deficit (sphere_volume_deficit) is not in them"};
  out.file("stl.json") << manifest.dump(2) << "\n";
  return manifest;
}

}  // namespace packbed
