#pragma once
// The structure stage of the analysis: g(r), bond order and coordination of the levelled bed's
// particles, and optionally the Laguerre tessellation, summarised as histograms and means.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/packing.hpp"
#include "porosity/structure.hpp"

namespace packbed {

struct StructureSummary {
  std::vector<porosity::RdfBin> rdf;
  double rdf_bin = 0.0, number_density = 0.0;
  std::int64_t references = 0;
  double q4_mean = 0.0, q6_mean = 0.0;
  double neighbour_cutoff = 1.2;     // times the sum of radii
  double crystal_fraction = 0.0;     // crystal-like particles (>= 7 solid bonds)
  bool ordered = false;              // crystal_fraction > ordered_threshold
  double ordered_threshold = 0.10;
  double contact_tolerance = 0.01;   // relative gap for a contact
  double mean_coordination = 0.0;
  std::vector<std::int64_t> coordination_histogram;  // index = number of contacts
  // Laguerre (radical) tessellation, see porosity/laguerre.hpp.
  bool laguerre = false;
  std::int64_t laguerre_cells = 0, laguerre_clipped = 0, laguerre_hidden = 0;
  double local_packing_fraction_mean = 0.0;           // all reference cells
  double local_packing_fraction_interior_mean = 0.0;  // unclipped cells only (exact volumes)
  double local_packing_fraction_bin = 0.02;
  std::vector<std::int64_t> local_packing_fraction_histogram;  // bins [k, k+1) * bin over [0, 1]
  double pore_diameter_mean = 0.0, pore_diameter_bin = 0.0;    // [m]
  std::vector<std::int64_t> pore_diameter_histogram;           // bins [k, k+1) * bin, last = [2d, inf)
};

namespace porosity {

// The domain the particles live in: the free space between the floor and the level.
struct StructureDomain {
  double level = 0.0;                                   // [m]
  double free_area = 0.0;                               // of the cross-section [m^2]
  std::function<int(const Vec3&)> region_of;            // region cell of a point, -1 outside the domain
  std::function<double(const Vec3&)> boundary_distance; // to the nearest wall, the floor or the level
};

struct StructureRequest {
  bool laguerre = true;
  int laguerre_clip_points = 400;
  std::uint64_t seed = 0;
};

// `kept`: the particles below the level (neighbours); references: those centred in [z_min, z_max].
StructureSummary summarise_structure(const Packing& packing, const std::vector<std::int32_t>& kept, double z_min,
                                     double z_max, double mean_diameter, const StructureDomain& domain,
                                     const StructureRequest& request);

}  // namespace porosity
}  // namespace packbed
