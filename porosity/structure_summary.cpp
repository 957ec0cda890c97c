#include "porosity/structure_summary.hpp"

#include <algorithm>
#include <cmath>

#include "porosity/laguerre.hpp"

namespace packbed::porosity {
namespace {

void add_order_and_contacts(StructureSummary& st, const Packing& packing, const std::vector<std::int32_t>& refs,
                            const std::vector<std::int32_t>& kept) {
  const BondOrder bo = bond_order(packing, refs, kept, st.neighbour_cutoff);
  std::int64_t crystal = 0;
  for (std::size_t a = 0; a < refs.size(); ++a) {
    st.q4_mean += bo.q4[a];
    st.q6_mean += bo.q6[a];
    crystal += bo.crystal_like[a];
  }
  if (!refs.empty()) {
    st.q4_mean /= static_cast<double>(refs.size());
    st.q6_mean /= static_cast<double>(refs.size());
    st.crystal_fraction = static_cast<double>(crystal) / static_cast<double>(refs.size());
  }
  st.ordered = st.crystal_fraction > st.ordered_threshold;
  const std::vector<int> z = coordination_numbers(packing, refs, kept, st.contact_tolerance);
  for (int v : z) {
    if (static_cast<std::size_t>(v) >= st.coordination_histogram.size())
      st.coordination_histogram.resize(static_cast<std::size_t>(v) + 1, 0);
    ++st.coordination_histogram[static_cast<std::size_t>(v)];
    st.mean_coordination += v;
  }
  if (!z.empty()) st.mean_coordination /= static_cast<double>(z.size());
}

void add_laguerre(StructureSummary& st, const Packing& packing, const std::vector<std::int32_t>& refs,
                  const std::vector<std::int32_t>& kept, double z_min, double z_max, double d,
                  const StructureDomain& domain, const StructureRequest& request) {
  const LaguerreResult lg = laguerre_analysis(packing, kept, refs, z_min, z_max, domain.region_of,
                                              domain.boundary_distance, request.laguerre_clip_points, request.seed);
  st.laguerre = true;
  st.laguerre_cells = static_cast<std::int64_t>(refs.size());
  st.laguerre_hidden = lg.hidden;
  st.local_packing_fraction_histogram.assign(static_cast<std::size_t>(std::lround(1 / st.local_packing_fraction_bin)), 0);
  std::int64_t interior = 0;
  for (std::size_t a = 0; a < refs.size(); ++a) {
    const double phi = lg.local_packing_fraction[a];
    st.local_packing_fraction_mean += phi;
    if (lg.clipped[a]) {
      ++st.laguerre_clipped;
    } else {
      st.local_packing_fraction_interior_mean += phi;
      ++interior;
    }
    const std::size_t b = std::min(st.local_packing_fraction_histogram.size() - 1,
                                   static_cast<std::size_t>(phi / st.local_packing_fraction_bin));
    ++st.local_packing_fraction_histogram[b];
  }
  if (!refs.empty()) st.local_packing_fraction_mean /= static_cast<double>(refs.size());
  if (interior > 0) st.local_packing_fraction_interior_mean /= static_cast<double>(interior);
  st.pore_diameter_bin = d / 40;
  st.pore_diameter_histogram.assign(80, 0);  // up to 2 d; the last bin holds everything larger
  for (double pd : lg.pore_diameters) {
    st.pore_diameter_mean += pd;
    const std::size_t b = std::min<std::size_t>(79, static_cast<std::size_t>(pd / st.pore_diameter_bin));
    ++st.pore_diameter_histogram[b];
  }
  if (!lg.pore_diameters.empty()) st.pore_diameter_mean /= static_cast<double>(lg.pore_diameters.size());
}

}  // namespace

StructureSummary summarise_structure(const Packing& packing, const std::vector<std::int32_t>& kept, double z_min,
                                     double z_max, double mean_diameter, const StructureDomain& domain,
                                     const StructureRequest& request) {
  StructureSummary st;
  std::vector<std::int32_t> refs;
  for (std::int32_t i : kept) {
    const double z = packing.centres(2, i);
    if (z >= z_min && z <= z_max) refs.push_back(i);
  }
  st.references = static_cast<std::int64_t>(refs.size());
  st.number_density = static_cast<double>(kept.size()) / (domain.free_area * domain.level);
  st.rdf_bin = mean_diameter / 50;
  auto inside = [&](const Vec3& x) { return domain.region_of(x) >= 0; };
  st.rdf = radial_distribution(packing, refs, kept, st.number_density, 4 * mean_diameter, st.rdf_bin, inside);
  add_order_and_contacts(st, packing, refs, kept);
  if (request.laguerre) add_laguerre(st, packing, refs, kept, z_min, z_max, mean_diameter, domain, request);
  return st;
}

}  // namespace packbed::porosity
