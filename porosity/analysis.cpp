#include "porosity/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/bed_level.hpp"
#include "porosity/cell_gap.hpp"
#include "porosity/cell_index.hpp"
#include "porosity/sample_stats.hpp"
#include "porosity/cell_section.hpp"
#include "porosity/correlations.hpp"
#include "porosity/monte_carlo.hpp"
#include "porosity/overlaps.hpp"
#include "porosity/region.hpp"
#include "porosity/sphere_locator.hpp"

namespace packbed {
namespace {

using porosity::Region;

constexpr double column_width_diameters = 2.0;

std::string mm(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v * 1e3 << " mm";
  return s.str();
}

// Whether the sphere's horizontal footprint can reach the cell (annulus and angular interval).
bool may_touch(const RegionCell& cell, double c, double phi, double r) {
  if (c + r < cell.r_min || c - r > cell.r_max) return false;
  if (!cell.split || c <= r) return true;
  const double half = std::asin(std::min(1.0, r / c)) + 1e-12;
  const double width = cell.theta_max - cell.theta_min;
  double psi = std::fmod(phi - cell.theta_min, 2 * M_PI);
  if (psi < 0) psi += 2 * M_PI;
  // Inside [0, width] widened by `half` on both sides, on the circle.
  return psi <= width + half || psi >= 2 * M_PI - half;
}

// Distance from x to the nearest wall other than the floor (the outer wall, tubes, plates).
double side_wall_distance(const WallSet& walls, const Vec3& x) {
  double dist = INFINITY;
  for (const Wall& wall : walls.walls)
    if (!std::holds_alternative<Floor>(wall)) dist = std::min(dist, std::fabs(signed_distance(wall, x)));
  return dist;
}

// 1 - solid / free, or NaN when that is no porosity: no free volume, or a value outside [0, 1] (spheres
// sharing space counted twice). Rounding just outside the range is clamped.
double porosity_of(double solid, double free) {
  if (!(free > 0)) return std::nan("");
  const double p = 1.0 - solid / free;
  if (p < -1e-9 || p > 1 + 1e-9) return std::nan("");
  return std::clamp(p, 0.0, 1.0);
}

// What the stages share: the scene's cells and walls, and the spheres kept below the level.
struct Context {
  const Packing& packing;
  const Scene& scene;
  const AnalysisOptions& options;
  double R = 0.0;  // outer wall face
  WallSet walls;
  porosity::CellIndex index;
  std::vector<porosity::CrossSection> sections;
  std::vector<std::int32_t> kept;  // spheres centred at or below the level
  std::vector<char> included;      // cells the windows cover
  int stages_done = 0, stages_total = 0;

  Context(const Packing& p, const Scene& s, const AnalysisOptions& o)
      : packing(p), scene(s), options(o), R(outer_face_radius(s)), walls(build_walls(s)), index(region_cells(s)) {
    for (const RegionCell& c : index.cells()) sections.push_back(porosity::cell_section(c));
  }
  const std::vector<RegionCell>& cells() const { return index.cells(); }
  void stage_done() {
    if (options.progress) options.progress(++stages_done, stages_total);
  }
};

// Particle sizes from the packing itself (it may come from a file).
void measure_sizes(AnalysisReport& rep, const Packing& packing) {
  double sum_d = 0.0, sum_r2 = 0.0, sum_r3 = 0.0;
  rep.min_radius = INFINITY;
  for (Eigen::Index i = 0; i < packing.radii.size(); ++i) {
    const double r = packing.radii[i];
    sum_d += 2 * r;
    sum_r2 += r * r;
    sum_r3 += r * r * r;
    rep.min_radius = std::min(rep.min_radius, r);
    rep.max_radius = std::max(rep.max_radius, r);
  }
  rep.mean_diameter = sum_d / static_cast<double>(packing.size());
  rep.sauter_diameter = 2 * sum_r3 / sum_r2;
}

// Levelling and the bed span: the level, the spheres kept below it, the span the windows share.
void level_and_span(AnalysisReport& rep, Context& cx, const porosity::BedLevel& bed) {
  const AnalysisParameters& ap = cx.scene.analysis;
  rep.column_width = bed.column_width;
  rep.level = bed.level;
  rep.columns = bed.columns;
  rep.level_x = bed.level_x;
  rep.level_y = bed.level_y;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(cx.packing.size()); ++i)
    if (cx.packing.centres(2, i) <= rep.level) cx.kept.push_back(i);
  rep.spheres_below_level = static_cast<std::int64_t>(cx.kept.size());
  rep.floor_margin = floor_margin_diameters * rep.mean_diameter;
  rep.bed_z_min = rep.floor_margin;
  rep.bed_z_max = rep.level - rep.max_radius;
  const double span = rep.bed_z_max - rep.bed_z_min;
  if (span < ap.window_height) {
    // Below the floor margin the bed has no span at all: say so rather than print a reversed range.
    const std::string extent = span > 0 ? "(z = " + mm(rep.bed_z_min) + " .. " + mm(rep.bed_z_max) + ") is " + mm(span) + " high"
                                        : "has no height: its top (level " + mm(rep.level) + " minus the largest radius, z = " +
                                              mm(rep.bed_z_max) + ") is not above the floor margin z = " + mm(rep.bed_z_min);
    throw InputError("analysis.window_height",
                     "the levelled bed (3 mean diameters above the floor to the level minus the largest radius) " + extent +
                         ", less than one " + mm(ap.window_height) + " window (lowest column top at x = " + mm(rep.level_x) +
                         ", y = " + mm(rep.level_y) + "); use a taller bed or a smaller analysis.window_height");
  }
  for (std::int32_t i : cx.kept) {
    const double z = cx.packing.centres(2, i);
    if (z >= rep.bed_z_min && z <= rep.bed_z_max) ++rep.spheres_in_bed;
  }
}

// Cells and windows: each cell over the bed span (under-filled ones over their own), which cells the
// windows cover, and the windows spread over the span.
void lay_out_cells_and_windows(AnalysisReport& rep, Context& cx, const porosity::BedLevel& bed) {
  const AnalysisParameters& ap = cx.scene.analysis;
  const std::vector<RegionCell>& cells = cx.cells();
  cx.included.assign(cells.size(), 1);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const porosity::CellLevel& cl = bed.cells[k];
    CellPorosity cp;
    cp.cell = cells[k];
    cp.accessible = cl.accessible;
    cp.admits_all_sizes = cl.admits_all_sizes;
    cp.under_filled = cl.under_filled;
    cp.level = cl.level;
    cp.z_min = rep.bed_z_min;
    cp.z_max = cl.under_filled ? std::max(rep.bed_z_min, cl.top) : rep.bed_z_max;
    cp.free_volume = cells[k].area * (cp.z_max - cp.z_min);
    if (!cp.accessible && ap.exclude_inaccessible) cx.included[k] = 0;
    if (cp.under_filled) {
      cx.included[k] = 0;
      rep.under_filled_cells.push_back(cells[k].name);
    }
    if (!cx.included[k]) rep.excluded_cells.push_back(cells[k].name);
    rep.cells.push_back(cp);
  }
  double included_area = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cx.included[k]) included_area += cells[k].area;
  const int nw = ap.window_count;
  const double span = rep.bed_z_max - rep.bed_z_min;
  for (int w = 0; w < nw; ++w) {
    PorosityWindow win;
    win.z_min = nw == 1 ? rep.bed_z_min + 0.5 * (span - ap.window_height)
                        : rep.bed_z_min + w * (span - ap.window_height) / (nw - 1);
    win.z_max = win.z_min + ap.window_height;
    win.free_volume = included_area * ap.window_height;
    rep.windows.push_back(win);
  }
  if (!rep.under_filled_cells.empty()) {
    std::string names;
    for (const std::string& n : rep.under_filled_cells) names += (names.empty() ? "" : ", ") + n;
    rep.warnings.push_back(std::to_string(rep.under_filled_cells.size()) +
                           " cells admit only part of the size distribution and filled below the bed's top (" + names +
                           "): each cell's porosity is over its own filled span (porosity.cells[].z_max), and they are "
                           "left out of the windows");
  }
}

// Exact solid volumes: windows use the whole disk (closed form for almost every sphere) minus what
// lies in excluded cells; cells use their own cross-sections over their spans. Fixed chunks of
// spheres, each summed on its own and the chunks added in order: the same bits for any thread count.
void exact_solid_volumes(AnalysisReport& rep, const Context& cx, std::vector<double>& window_solid,
                         std::vector<double>& cell_solid) {
  const std::vector<RegionCell>& cells = cx.cells();
  const porosity::CrossSection disk = porosity::annulus_section(0.0, cx.R);
  const int nw = static_cast<int>(rep.windows.size());
  const int nk = static_cast<int>(cx.kept.size());
  const int chunk = 512, n_chunks = (nk + chunk - 1) / chunk;
  const std::size_t stride = static_cast<std::size_t>(nw) + cells.size();
  std::vector<double> partial(static_cast<std::size_t>(n_chunks) * stride, 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int ch = 0; ch < n_chunks; ++ch) {
    double* ws = &partial[static_cast<std::size_t>(ch) * stride];
    double* cs = ws + nw;
    for (int a = ch * chunk; a < std::min(nk, (ch + 1) * chunk); ++a) {
      const std::int32_t i = cx.kept[static_cast<std::size_t>(a)];
      const Vec3 x = cx.packing.centres.col(i);
      const double r = cx.packing.radii[i];
      for (int w = 0; w < nw; ++w) {
        const PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
        if (x.z() + r <= win.z_min || x.z() - r >= win.z_max) continue;
        ws[w] += porosity::sphere_volume_in(Region{win.z_min, win.z_max, disk}, x, r);
      }
      const double c = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (!may_touch(cells[k], c, phi, r)) continue;
        const CellPorosity& cp = rep.cells[k];
        if (x.z() + r > cp.z_min && x.z() - r < cp.z_max)
          cs[k] += porosity::sphere_volume_in(Region{cp.z_min, cp.z_max, cx.sections[k]}, x, r);
        if (cx.included[k]) continue;
        for (int w = 0; w < nw; ++w) {
          const PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
          if (x.z() + r <= win.z_min || x.z() - r >= win.z_max) continue;
          ws[w] -= porosity::sphere_volume_in(Region{win.z_min, win.z_max, cx.sections[k]}, x, r);
        }
      }
    }
  }
  window_solid.assign(static_cast<std::size_t>(nw), 0.0);
  cell_solid.assign(cells.size(), 0.0);
  for (int ch = 0; ch < n_chunks; ++ch) {
    const double* ws = &partial[static_cast<std::size_t>(ch) * stride];
    for (int w = 0; w < nw; ++w) window_solid[static_cast<std::size_t>(w)] += ws[w];
    for (std::size_t k = 0; k < cells.size(); ++k) cell_solid[k] += ws[static_cast<std::size_t>(nw) + k];
  }
}

// Overlaps: totals always; with subtract_overlaps each pair lens leaves the window and cell that hold
// its contact point.
void correct_overlaps(AnalysisReport& rep, const Context& cx, const std::vector<porosity::Overlap>& overlaps,
                      std::vector<double>& window_solid, std::vector<double>& cell_solid) {
  for (const porosity::Overlap& o : overlaps) {
    rep.overlap_volume_total += o.volume;
    rep.max_overlap = std::max(rep.max_overlap, o.depth);
    if (o.point.z() >= rep.bed_z_min && o.point.z() <= rep.bed_z_max) rep.overlap_volume_bed += o.volume;
  }
  if (!cx.options.subtract_overlaps) return;
  for (const porosity::Overlap& o : overlaps) {
    const int k = cx.index.locate(o.point.x(), o.point.y());
    for (std::size_t w = 0; w < rep.windows.size(); ++w) {
      const PorosityWindow& win = rep.windows[w];
      if (o.point.z() >= win.z_min && o.point.z() < win.z_max && (k < 0 || cx.included[static_cast<std::size_t>(k)]))
        window_solid[w] -= o.volume;
    }
    if (k < 0) continue;
    const CellPorosity& cp = rep.cells[static_cast<std::size_t>(k)];
    if (o.point.z() >= cp.z_min && o.point.z() < cp.z_max) cell_solid[static_cast<std::size_t>(k)] -= o.volume;
  }
}

// Porosities from the solid volumes; a value outside [0, 1] becomes NaN and a warning.
void exact_porosities(AnalysisReport& rep, const std::vector<double>& window_solid, const std::vector<double>& cell_solid) {
  std::vector<double> values;
  std::vector<std::string> impossible;
  for (std::size_t w = 0; w < rep.windows.size(); ++w) {
    PorosityWindow& win = rep.windows[w];
    win.solid_volume = window_solid[w];
    win.exact_porosity = porosity_of(win.solid_volume, win.free_volume);
    win.porosity = win.exact_porosity;
    values.push_back(win.exact_porosity);
    if (std::isnan(win.exact_porosity)) impossible.push_back("window " + std::to_string(w + 1));
  }
  rep.exact_bulk_mean = sample_mean(values);
  rep.exact_bulk_std = sample_std(values);
  for (std::size_t k = 0; k < rep.cells.size(); ++k) {
    CellPorosity& cp = rep.cells[k];
    cp.solid_volume = cell_solid[k];
    if (cp.free_volume > 0) {
      cp.porosity = porosity_of(cp.solid_volume, cp.free_volume);
      if (std::isnan(cp.porosity)) impossible.push_back(cp.cell.name);
    } else {
      cp.porosity = cp.under_filled ? std::nan("") : 1.0;  // an empty span (under-filled) has no porosity
    }
  }
  if (!impossible.empty()) {
    std::string names;
    for (const std::string& n : impossible) names += (names.empty() ? "" : ", ") + n;
    rep.warnings.push_back("the exact solid volume exceeds the free volume in " + names +
                           " (spheres sharing space are counted twice): those porosities are reported as null");
  }
  rep.bulk_mean = rep.exact_bulk_mean;
  rep.bulk_std = rep.exact_bulk_std;
}

// The free space of the windows (included cells), with a cheap lower bound on the distance to its
// boundary: cells meet only at walls, except where plates start off the axis, where sectors also meet
// on the plates' centre-lines continued to the axis.
porosity::FreeSpace window_free_space(const Context& cx, double z_probe) {
  porosity::FreeSpace in_free;
  in_free.contains = [&cx](double x, double y) {
    const int k = cx.index.locate(x, y);
    return k >= 0 && cx.included[static_cast<std::size_t>(k)];
  };
  in_free.boundary_distance = [&cx, z_probe](double x, double y) {
    double dist = side_wall_distance(cx.walls, Vec3(x, y, z_probe));
    const double inner = cx.scene.plates.inner_radius;
    if (inner > 0)
      for (double a : cx.scene.plates.angles) {
        const double u = std::clamp(x * std::cos(a) + y * std::sin(a), 0.0, inner);
        dist = std::min(dist, std::hypot(x - u * std::cos(a), y - u * std::sin(a)));
      }
    return dist;
  };
  return in_free;
}

// Monte Carlo windows (porosity_method = mc): mc_points shared evenly by the windows.
void monte_carlo_windows(AnalysisReport& rep, const Context& cx) {
  const AnalysisParameters& ap = cx.scene.analysis;
  const porosity::SphereLocator locator(cx.packing, cx.kept);
  const porosity::FreeSpace in_free = window_free_space(cx, 0.5 * (rep.bed_z_min + rep.bed_z_max));
  const int nw = static_cast<int>(rep.windows.size());
  const std::int64_t per_window = std::max<std::int64_t>(1, ap.mc_points / nw);
  std::vector<double> values;
  double var_sum = 0.0;
  for (int w = 0; w < nw; ++w) {
    PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
    const auto res = porosity::monte_carlo_porosity(locator, in_free, cx.R, win.z_min, win.z_max, per_window,
                                                    cx.scene.seed * 1000003ULL + static_cast<std::uint64_t>(w));
    win.mc_porosity = res.porosity;
    win.mc_standard_error = res.standard_error;
    win.mc_points = res.points;
    win.porosity = res.porosity;
    values.push_back(res.porosity);
    var_sum += res.standard_error * res.standard_error;
    rep.mc_points += res.points;
  }
  rep.mc_bulk_mean = sample_mean(values);
  rep.mc_bulk_std = sample_std(values);
  rep.mc_standard_error = std::sqrt(var_sum) / nw;
  rep.bulk_mean = *rep.mc_bulk_mean;
  rep.bulk_std = *rep.mc_bulk_std;
}

// Radial profiles over the bed span.
void profiles(AnalysisReport& rep, const Context& cx) {
  const AnalysisOptions& o = cx.options;
  rep.profile_bin = cx.scene.analysis.profile_bin > 0 ? cx.scene.analysis.profile_bin : rep.mean_diameter / 40;
  if (o.profile)
    rep.profile = porosity::surface_profile(cx.packing, cx.kept, cx.scene, rep.bed_z_min, rep.bed_z_max, rep.profile_bin);
  if (o.shell_profile) {
    std::vector<RegionCell> shell_cells;
    for (std::size_t k = 0; k < cx.cells().size(); ++k)
      if (cx.included[k]) shell_cells.push_back(cx.cells()[k]);
    rep.shell_profile = porosity::shell_profile(cx.packing, cx.kept, shell_cells, cx.R, rep.bed_z_min, rep.bed_z_max,
                                                rep.profile_bin);
  }
  if (o.window_profiles)
    for (const PorosityWindow& w : rep.windows)
      rep.window_profiles.push_back(porosity::surface_profile(cx.packing, cx.kept, cx.scene, w.z_min, w.z_max, rep.profile_bin));
}

StructureSummary structure(const AnalysisReport& rep, const Context& cx) {
  porosity::StructureDomain domain;
  domain.level = rep.level;
  for (const RegionCell& c : cx.cells()) domain.free_area += c.area;
  const double level = rep.level;
  domain.region_of = [&cx, level](const Vec3& x) { return x.z() < 0 || x.z() > level ? -1 : cx.index.locate(x.x(), x.y()); };
  domain.boundary_distance = [&cx, level](const Vec3& x) {
    return std::min({x.z(), level - x.z(), side_wall_distance(cx.walls, x)});
  };
  porosity::StructureRequest request;
  request.laguerre = cx.options.laguerre;
  request.laguerre_clip_points = cx.options.laguerre_clip_points;
  request.seed = cx.scene.seed * 31ULL + 5;
  return porosity::summarise_structure(cx.packing, cx.kept, rep.bed_z_min, rep.bed_z_max, rep.mean_diameter, domain,
                                       request);
}

// Correlations at D/d and per cell at D'/d, and the permeability of the cells as parallel channels.
void correlations_and_permeability(AnalysisReport& rep, const Context& cx) {
  const double d = rep.mean_diameter, R = cx.R;
  rep.D_over_d = cx.scene.container.diameter / d;
  rep.jeschar = porosity::jeschar_porosity(rep.D_over_d);
  rep.sonntag = porosity::sonntag_porosity(rep.D_over_d);
  rep.de_klerk = porosity::de_klerk_porosity(rep.D_over_d);
  const double ds = rep.sauter_diameter;
  double flow = 0.0, flow_corr = 0.0, area_sum = 0.0;
  for (CellPorosity& cp : rep.cells) {
    cp.gap = porosity::cell_gap(cp.cell);
    cp.gap_over_d = cp.gap / d;
    if (cp.gap_over_d > 0) {
      cp.jeschar = porosity::jeschar_porosity(cp.gap_over_d);
      cp.sonntag = porosity::sonntag_porosity(cp.gap_over_d);
      cp.de_klerk = porosity::de_klerk_porosity(cp.gap_over_d);
    }
    if (!cp.accessible || !(cp.porosity < 1.0) || cp.gap <= 0) continue;  // NaN porosity: no channel
    cp.permeability = porosity::wall_corrected_permeability(ds, cp.gap, cp.porosity);
    flow += cp.permeability * cp.cell.area;
    flow_corr += porosity::wall_corrected_permeability(ds, cp.gap, std::min(0.99, cp.de_klerk)) * cp.cell.area;
    area_sum += cp.cell.area;
  }
  rep.permeability = area_sum > 0 ? flow / area_sum : 0.0;
  const AnalysisOptions& o = cx.options;
  rep.reference_source = o.reference_porosity ? "given" : "de_klerk";
  rep.reference_porosity = o.reference_porosity ? *o.reference_porosity : rep.de_klerk;
  rep.reference_permeability = porosity::wall_corrected_permeability(ds, 2 * R, rep.reference_porosity);
  const double container_area = M_PI * R * R;
  rep.flow_gain = flow / (rep.reference_permeability * container_area) - 1.0;
  rep.flow_gain_correlation =
      flow_corr / (porosity::wall_corrected_permeability(ds, 2 * R, rep.de_klerk) * container_area) - 1.0;
}

}  // namespace

AnalysisOptions table_analysis() {
  AnalysisOptions o;
  o.profile = false;
  o.structure = false;
  o.laguerre = false;
  return o;
}

AnalysisReport analyse(const Packing& packing, const Scene& scene) { return analyse(packing, scene, AnalysisOptions{}); }

AnalysisReport analyse(const Packing& packing, const Scene& scene, const AnalysisOptions& options) {
  const AnalysisParameters& ap = scene.analysis;
  if (packing.size() == 0) throw InputError("packing", "no spheres to analyse");
  if (ap.window_count < 1) throw InputError("analysis.window_count", "must be at least 1");
  if (!(ap.window_height > 0)) throw InputError("analysis.window_height", "must be positive");

  AnalysisReport rep;
  rep.method = ap.porosity_method == AnalysisParameters::PorosityMethod::mc ? "mc" : "exact";
  rep.exclude_inaccessible = ap.exclude_inaccessible;
  rep.overlaps_subtracted = options.subtract_overlaps;
  rep.spheres = static_cast<std::int64_t>(packing.size());
  rep.container_diameter = scene.container.diameter;
  Context cx(packing, scene, options);
  cx.stages_total = 4 + (rep.method == "mc") + (options.profile || options.shell_profile || options.window_profiles) +
                    options.structure;
  measure_sizes(rep, packing);

  // Faults of the packing as given, and the pair overlaps the windows may need.
  std::vector<std::int32_t> in_container;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i)
    if (porosity::centre_in_container(cx.walls, packing.centres.col(i))) in_container.push_back(i);
  const std::vector<porosity::Overlap> all_overlaps = porosity::find_overlaps(packing, in_container, rep.max_radius);
  rep.faults = porosity::find_faults(packing, cx.walls, all_overlaps);
  for (const std::string& m : rep.faults.messages(rep.spheres)) rep.warnings.push_back(m);
  cx.stage_done();

  const porosity::BedLevel bed = porosity::level_bed(packing, cx.index, cx.walls, column_width_diameters * rep.mean_diameter,
                                                     rep.min_radius, rep.max_radius);
  level_and_span(rep, cx, bed);
  lay_out_cells_and_windows(rep, cx, bed);
  cx.stage_done();

  std::vector<double> window_solid, cell_solid;
  exact_solid_volumes(rep, cx, window_solid, cell_solid);
  // Only pairs of spheres kept below the level are part of the analysed bed.
  std::vector<porosity::Overlap> overlaps;
  for (const porosity::Overlap& o : all_overlaps)
    if (packing.centres(2, o.i) <= rep.level && packing.centres(2, o.j) <= rep.level) overlaps.push_back(o);
  correct_overlaps(rep, cx, overlaps, window_solid, cell_solid);
  exact_porosities(rep, window_solid, cell_solid);
  cx.stage_done();

  if (rep.method == "mc") {
    monte_carlo_windows(rep, cx);
    cx.stage_done();
  }
  if (!std::isfinite(rep.bulk_mean))
    throw InputError("packing", "no bulk porosity: " + rep.warnings.back() +
                                    "; analyse with analysis.porosity_method = \"mc\", which counts shared volume once");
  if (options.profile || options.shell_profile || options.window_profiles) {
    profiles(rep, cx);
    cx.stage_done();
  }
  if (options.structure) {
    rep.structure = structure(rep, cx);
    cx.stage_done();
  }
  correlations_and_permeability(rep, cx);
  cx.stage_done();
  return rep;
}

}  // namespace packbed
