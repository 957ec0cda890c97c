#include "report/analysis_report.hpp"

#include <cmath>

#include "report/svg_plot.hpp"

namespace packbed {

nlohmann::json to_json(const SeedEnsemble& e) {
  auto stats = [](const SampleStats& s, const std::vector<double>& values) {
    return nlohmann::json{{"mean", s.mean}, {"std", s.std}, {"stderr", s.standard_error}, {"k", s.n}, {"values", values}};
  };
  nlohmann::json j = stats(e.bulk_stats, e.bulk);
  j["seeds"] = e.seeds;
  nlohmann::json cells = nlohmann::json::array();
  for (const CellEnsemble& c : e.cells) {
    nlohmann::json cell = stats(c.porosity, c.values);
    cell["name"] = c.name;
    cells.push_back(std::move(cell));
  }
  j["cells"] = std::move(cells);
  return j;
}

nlohmann::json to_json(const AnalysisReport& r) {
  using nlohmann::json;
  json por;
  por["method"] = r.method;
  por["level"] = r.level;
  por["bed"] = {{"z_min", r.bed_z_min}, {"z_max", r.bed_z_max}, {"floor_margin", r.floor_margin},
                {"column_width", r.column_width}, {"columns", r.columns},
                {"level_column_x", r.level_x}, {"level_column_y", r.level_y},
                {"definition", "level = lowest column top (columns 2 mean diameters wide) over the cells that admit every "
                               "particle size; bed = 3 mean diameters above the floor to level minus the largest radius; "
                               "spheres centred above the level excluded; cells admitting only smaller sizes have their own "
                               "level and, when filled below the bed's top, are under-filled: porosity over their own span, "
                               "left out of the windows"}};
  por["spheres"] = {{"total", r.spheres}, {"below_level", r.spheres_below_level}, {"in_bed", r.spheres_in_bed}};
  json bulk = {{"mean", r.bulk_mean}, {"std", r.bulk_std}, {"method", r.method},
               {"exact_mean", r.exact_bulk_mean}, {"exact_std", r.exact_bulk_std}};
  if (r.mc_bulk_mean) {
    bulk["mc_mean"] = *r.mc_bulk_mean;
    bulk["mc_std"] = *r.mc_bulk_std;
    bulk["mc_standard_error"] = *r.mc_standard_error;
    bulk["mc_points"] = r.mc_points;
  }
  por["bulk"] = bulk;
  json windows = json::array();
  for (const PorosityWindow& w : r.windows) {
    json jw = {{"z_min", w.z_min}, {"z_max", w.z_max}, {"porosity", w.porosity}, {"exact", w.exact_porosity},
               {"solid_volume", w.solid_volume}, {"free_volume", w.free_volume}};
    if (w.mc_porosity) {
      jw["mc"] = *w.mc_porosity;
      jw["mc_standard_error"] = *w.mc_standard_error;
      jw["mc_points"] = w.mc_points;
    }
    windows.push_back(jw);
  }
  por["windows"] = windows;
  json cells = json::array();
  for (const CellPorosity& c : r.cells)
    cells.push_back({{"name", c.cell.name}, {"r_min", c.cell.r_min}, {"r_max", c.cell.r_max},
                     {"theta_min", c.cell.theta_min}, {"theta_max", c.cell.theta_max}, {"z_min", c.z_min},
                     {"z_max", c.z_max}, {"porosity", c.porosity}, {"accessible", c.accessible},
                     {"area", c.cell.area}, {"max_radius", c.cell.max_radius}, {"solid_volume", c.solid_volume},
                     {"free_volume", c.free_volume}, {"gap", c.gap}, {"gap_over_d", c.gap_over_d},
                     {"jeschar", c.jeschar}, {"sonntag", c.sonntag}, {"de_klerk", c.de_klerk},
                     {"permeability", c.permeability}, {"level", c.level},
                     {"admits_all_sizes", c.admits_all_sizes}, {"under_filled", c.under_filled}});
  por["cells"] = cells;
  por["excluded_cells"] = r.excluded_cells;
  por["under_filled_cells"] = r.under_filled_cells;
  por["exclude_inaccessible"] = r.exclude_inaccessible;
  const porosity::PackingFaults& f = r.faults;
  por["faults"] = {{"tolerance", f.tolerance}, {"outside_container", f.outside_container}, {"in_walls", f.in_walls},
                   {"overlapping_pairs", f.overlapping_pairs}, {"max_overlap_relative", f.max_overlap_relative},
                   {"max_wall_overlap_relative", f.max_wall_overlap_relative},
                   {"definition", "spheres centred outside the container; spheres overlapping a wall, and pairs overlapping "
                                  "each other, by more than tolerance times the (smaller) diameter"}};
  por["overlap"] = {{"total_volume", r.overlap_volume_total}, {"bed_volume", r.overlap_volume_bed},
                    {"max_depth", r.max_overlap}, {"subtracted", r.overlaps_subtracted}};
  por["profile"] = {{"method", "surface"}, {"reference", "outer wall"}, {"bin", r.profile_bin},
                    {"points", r.profile.size()}};
  if (!r.shell_profile.empty()) por["shell_profile"] = {{"method", "shell (exact)"}, {"bin", r.profile_bin}, {"points", r.shell_profile.size()}};
  if (!r.window_profiles.empty()) por["window_profiles"] = r.window_profiles.size();
  // Kept for scripts that read it: the nearest-wall profile was never written to a file and is no longer computed.
  por["wall_profile"] = {{"method", "not computed"}, {"reference", "nearest wall"}, {"bin", 0.0}, {"points", 0}};
  por["particles"] = {{"mean_diameter", r.mean_diameter}, {"sauter_diameter", r.sauter_diameter},
                      {"min_radius", r.min_radius}, {"max_radius", r.max_radius}};
  json out;
  out["porosity"] = por;
  if (r.structure) {
    const StructureSummary& s = *r.structure;
    out["structure"] = {{"references", s.references}, {"number_density", s.number_density}, {"rdf_bin", s.rdf_bin},
                        {"rdf_bins", s.rdf.size()}, {"q4_mean", s.q4_mean}, {"q6_mean", s.q6_mean},
                        {"neighbour_cutoff", s.neighbour_cutoff}, {"crystal_fraction", s.crystal_fraction},
                        {"ordered", s.ordered}, {"ordered_threshold", s.ordered_threshold},
                        {"order_criterion", "crystal-like: >= 7 solid bonds, bond solid when normalised q6 overlap > 0.7"},
                        {"contact_tolerance", s.contact_tolerance}, {"mean_coordination", s.mean_coordination},
                        {"coordination_histogram", s.coordination_histogram}};
    if (s.laguerre)
      out["structure"]["laguerre"] = {
          {"cells", s.laguerre_cells}, {"clipped", s.laguerre_clipped}, {"hidden", s.laguerre_hidden},
          {"clipping", "cells reaching a wall, the floor or the level: volume by Monte Carlo inside the free space"},
          {"local_packing_fraction_mean", s.local_packing_fraction_mean},
          {"local_packing_fraction_interior_mean", s.local_packing_fraction_interior_mean},
          {"local_packing_fraction_bin", s.local_packing_fraction_bin},
          {"local_packing_fraction_histogram", s.local_packing_fraction_histogram},
          {"pore_diameter_mean", s.pore_diameter_mean}, {"pore_diameter_bin", s.pore_diameter_bin},
          {"pore_diameter_histogram", s.pore_diameter_histogram},
          {"pore_definition", "largest empty sphere at each regular-tetrahedron power centre"}};
  }
  out["correlations"] = {{"D_over_d", r.D_over_d}, {"jeschar", r.jeschar}, {"sonntag", r.sonntag},
                         {"sonntag_eps_inf", 0.375}, {"de_klerk", r.de_klerk}, {"de_klerk_eps_inf", 0.391}};
  out["permeability"] = {{"model", "Kozeny-Carman with Mehta-Hawley wall factor per cell (D' = cell gap), Sauter diameter"},
                         {"bed", r.permeability}, {"reference_porosity", r.reference_porosity},
                         {"reference_source", r.reference_source}, {"reference", r.reference_permeability},
                         {"flow_gain_correlation", r.flow_gain_correlation}};
  // Measured cell porosities against a correlation's reference mix two sources: name it so.
  out["permeability"][r.reference_source == "given" ? "flow_gain" : "flow_gain_vs_de_klerk_reference"] = r.flow_gain;
  return out;
}

void write_profile_csv(std::ostream& out, const AnalysisReport& r) {
  out << "distance_m,porosity\n";
  out.precision(10);
  for (const porosity::ProfilePoint& p : r.profile) out << p.distance << ',' << p.porosity << '\n';
}

void write_shell_profile_csv(std::ostream& out, const AnalysisReport& r) {
  out << "distance_m,porosity\n";
  out.precision(10);
  for (const porosity::ProfilePoint& p : r.shell_profile) out << p.distance << ',' << p.porosity << '\n';
}

void write_window_profiles_csv(std::ostream& out, const AnalysisReport& r) {
  out << "distance_m";
  for (std::size_t w = 0; w < r.window_profiles.size(); ++w) out << ",window_" << w + 1;
  out << '\n';
  out.precision(10);
  if (r.window_profiles.empty()) return;
  // Same sampling for every window (same walls, same spacing), so rows line up.
  for (std::size_t k = 0; k < r.window_profiles[0].size(); ++k) {
    out << r.window_profiles[0][k].distance;
    for (const auto& prof : r.window_profiles) out << ',' << (k < prof.size() ? prof[k].porosity : std::nan(""));
    out << '\n';
  }
}

void write_rdf_csv(std::ostream& out, const AnalysisReport& r) {
  out << "r_m,g\n";
  out.precision(10);
  if (r.structure)
    for (const porosity::RdfBin& b : r.structure->rdf) out << b.r << ',' << b.g << '\n';
}

std::string profile_svg(const AnalysisReport& r) {
  std::vector<double> x, y;
  for (const porosity::ProfilePoint& p : r.profile) {
    x.push_back(p.distance);
    y.push_back(p.porosity);
  }
  return plot_svg({{"", x, y}}, {"Radial porosity profile (surface method)", "distance from outer wall [mm]", "porosity", 1e3, 0.0, std::nullopt});
}

std::string rdf_svg(const AnalysisReport& r) {
  std::vector<double> x, y;
  if (r.structure)
    for (const porosity::RdfBin& b : r.structure->rdf) {
      x.push_back(b.r / r.mean_diameter);
      y.push_back(b.g);
    }
  return plot_svg({{"", x, y}}, {"Radial distribution function", "r / d", "g(r)", 1.0, 0.0, std::nullopt});
}

}  // namespace packbed
