#include "porosity/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/wall_set.hpp"
#include "porosity/cell_index.hpp"
#include "porosity/cell_section.hpp"
#include "porosity/correlations.hpp"
#include "porosity/laguerre.hpp"
#include "porosity/monte_carlo.hpp"
#include "porosity/region.hpp"
#include "porosity/sphere_locator.hpp"
#include "porosity/svg_plot.hpp"
#include "porosity/wall_distance_profile.hpp"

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

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Lowest top of the free surface over columns of the given width lying inside radius R.
double free_surface_level(const Packing& p, double R, double width, int& columns_used, double& at_x, double& at_y) {
  const int n = std::max(1, static_cast<int>(std::floor(2 * R / width)));
  const double start = -0.5 * n * width;  // centred grid
  std::vector<double> top(static_cast<std::size_t>(n) * n, -INFINITY);
  std::vector<char> usable(top.size(), 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = start + i * width, y0 = start + j * width;
      const double fx = std::max(std::fabs(x0), std::fabs(x0 + width)), fy = std::max(std::fabs(y0), std::fabs(y0 + width));
      usable[static_cast<std::size_t>(i) * n + j] = fx * fx + fy * fy <= R * R;
    }
  bool any_usable = std::find(usable.begin(), usable.end(), 1) != usable.end();
  double overall = -INFINITY;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double x = p.centres(0, static_cast<Eigen::Index>(k)), y = p.centres(1, static_cast<Eigen::Index>(k));
    const double t = p.centres(2, static_cast<Eigen::Index>(k)) + p.radii[static_cast<Eigen::Index>(k)];
    overall = std::max(overall, t);
    const int i = static_cast<int>(std::floor((x - start) / width)), j = static_cast<int>(std::floor((y - start) / width));
    if (i < 0 || j < 0 || i >= n || j >= n) continue;
    double& c = top[static_cast<std::size_t>(i) * n + j];
    c = std::max(c, t);
  }
  double level = INFINITY;
  columns_used = 0;
  at_x = at_y = 0.0;
  for (std::size_t k = 0; k < top.size(); ++k)
    if ((usable[k] || !any_usable) && std::isfinite(top[k])) {
      if (top[k] < level) {
        level = top[k];
        at_x = start + (static_cast<double>(k / static_cast<std::size_t>(n)) + 0.5) * width;
        at_y = start + (static_cast<double>(k % static_cast<std::size_t>(n)) + 0.5) * width;
      }
      ++columns_used;
    }
  if (!std::isfinite(level)) {  // container narrower than a column: the whole bed is one column
    columns_used = 1;
    level = overall;
  }
  return level;
}

struct Overlap {
  Vec3 point;  // contact point (on the line of centres, at the radical-plane-free midpoint of the lens)
  double volume, depth;
};

std::vector<Overlap> find_overlaps(const Packing& p, const std::vector<std::int32_t>& ids, double r_max) {
  std::vector<Overlap> out;
  if (ids.empty()) return out;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::int32_t i : ids) {
    lo = lo.cwiseMin(p.centres.col(i));
    hi = hi.cwiseMax(p.centres.col(i));
  }
  CellGrid grid(lo, hi + Vec3::Constant(1e-12), 2 * r_max);
  for (std::int32_t i : ids) grid.insert(i, p.centres.col(i));
  for (std::int32_t i : ids) {
    const Vec3 xi = p.centres.col(i);
    grid.for_each_candidate(xi, 2 * r_max, [&](std::int32_t j) {
      if (j <= i) return;
      const Vec3 d = p.centres.col(j) - xi;
      const double dist = d.norm(), ri = p.radii[i], rj = p.radii[j];
      if (dist >= ri + rj) return;
      const double depth = ri + rj - dist;
      const Vec3 point = dist > 0 ? Vec3(xi + d * ((ri - depth / 2) / dist)) : xi;
      out.push_back({point, porosity::overlap_volume(ri, rj, dist), depth});
    });
  }
  return out;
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

}  // namespace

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
  const double R = outer_face_radius(scene);

  // Particle sizes from the packing itself (it may come from a file).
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
  const double d = rep.mean_diameter;

  // Levelling.
  rep.column_width = column_width_diameters * d;
  rep.level = free_surface_level(packing, R, rep.column_width, rep.columns, rep.level_x, rep.level_y);
  std::vector<std::int32_t> kept;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(packing.size()); ++i)
    if (packing.centres(2, i) <= rep.level) kept.push_back(i);
  rep.spheres_below_level = static_cast<std::int64_t>(kept.size());

  rep.floor_margin = floor_margin_diameters * d;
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
  for (std::int32_t i : kept) {
    const double z = packing.centres(2, i);
    if (z >= rep.bed_z_min && z <= rep.bed_z_max) ++rep.spheres_in_bed;
  }

  // Cells.
  const std::vector<RegionCell> cells = region_cells(scene);
  std::vector<porosity::CrossSection> sections;
  for (const RegionCell& c : cells) sections.push_back(porosity::cell_section(c));
  std::vector<char> included(cells.size(), 1);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    CellPorosity cp;
    cp.cell = cells[k];
    cp.accessible = cells[k].max_radius >= rep.min_radius * (1 - 1e-12);
    cp.z_min = rep.bed_z_min;
    cp.z_max = rep.bed_z_max;
    cp.free_volume = cells[k].area * span;
    if (!cp.accessible && ap.exclude_inaccessible) {
      included[k] = 0;
      rep.excluded_cells.push_back(cells[k].name);
    }
    rep.cells.push_back(cp);
  }
  double included_area = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (included[k]) included_area += cells[k].area;

  // Windows.
  const int nw = ap.window_count;
  for (int w = 0; w < nw; ++w) {
    PorosityWindow win;
    win.z_min = nw == 1 ? rep.bed_z_min + 0.5 * (span - ap.window_height)
                        : rep.bed_z_min + w * (span - ap.window_height) / (nw - 1);
    win.z_max = win.z_min + ap.window_height;
    win.free_volume = included_area * ap.window_height;
    rep.windows.push_back(win);
  }

  // Overlaps (DEM): total, in the bed, and per window / cell by contact point.
  const std::vector<Overlap> overlaps = find_overlaps(packing, kept, rep.max_radius);
  for (const Overlap& o : overlaps) {
    rep.overlap_volume_total += o.volume;
    rep.max_overlap = std::max(rep.max_overlap, o.depth);
    if (o.point.z() >= rep.bed_z_min && o.point.z() <= rep.bed_z_max) rep.overlap_volume_bed += o.volume;
  }
  const porosity::CellIndex index(cells);

  // Exact solid volume: windows use the whole disk (closed form for almost every sphere) minus what
  // lies in excluded cells; cells use their own cross-sections over the bed span.
  const porosity::CrossSection disk = porosity::annulus_section(0.0, R);
  // Fixed chunks of spheres, each summed on its own and the chunks added in order: the same bits for
  // any thread count and schedule.
  const int nk = static_cast<int>(kept.size());
  const int chunk = 512, n_chunks = (nk + chunk - 1) / chunk;
  const std::size_t stride = static_cast<std::size_t>(nw) + cells.size();
  std::vector<double> partial(static_cast<std::size_t>(n_chunks) * stride, 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int ch = 0; ch < n_chunks; ++ch) {
    double* ws = &partial[static_cast<std::size_t>(ch) * stride];
    double* cs = ws + nw;
    for (int a = ch * chunk; a < std::min(nk, (ch + 1) * chunk); ++a) {
      const std::int32_t i = kept[static_cast<std::size_t>(a)];
      const Vec3 x = packing.centres.col(i);
      const double r = packing.radii[i];
      for (int w = 0; w < nw; ++w) {
        const PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
        if (x.z() + r <= win.z_min || x.z() - r >= win.z_max) continue;
        ws[w] += porosity::sphere_volume_in(Region{win.z_min, win.z_max, disk}, x, r);
      }
      const double c = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
      const bool in_bed = x.z() + r > rep.bed_z_min && x.z() - r < rep.bed_z_max;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (!may_touch(cells[k], c, phi, r)) continue;
        if (in_bed) cs[k] += porosity::sphere_volume_in(Region{rep.bed_z_min, rep.bed_z_max, sections[k]}, x, r);
        if (included[k]) continue;
        for (int w = 0; w < nw; ++w) {
          const PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
          if (x.z() + r <= win.z_min || x.z() - r >= win.z_max) continue;
          ws[w] -= porosity::sphere_volume_in(Region{win.z_min, win.z_max, sections[k]}, x, r);
        }
      }
    }
  }
  std::vector<double> window_solid(static_cast<std::size_t>(nw), 0.0), cell_solid(cells.size(), 0.0);
  for (int ch = 0; ch < n_chunks; ++ch) {
    const double* ws = &partial[static_cast<std::size_t>(ch) * stride];
    for (int w = 0; w < nw; ++w) window_solid[static_cast<std::size_t>(w)] += ws[w];
    for (std::size_t k = 0; k < cells.size(); ++k) cell_solid[k] += ws[static_cast<std::size_t>(nw) + k];
  }
  if (options.subtract_overlaps)
    for (const Overlap& o : overlaps) {
      const int k = index.locate(o.point.x(), o.point.y());
      for (int w = 0; w < nw; ++w) {
        const PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
        if (o.point.z() >= win.z_min && o.point.z() < win.z_max && (k < 0 || included[static_cast<std::size_t>(k)]))
          window_solid[static_cast<std::size_t>(w)] -= o.volume;
      }
      if (k >= 0 && o.point.z() >= rep.bed_z_min && o.point.z() < rep.bed_z_max) cell_solid[static_cast<std::size_t>(k)] -= o.volume;
    }
  std::vector<double> exact_values;
  for (int w = 0; w < nw; ++w) {
    PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
    win.solid_volume = window_solid[static_cast<std::size_t>(w)];
    win.exact_porosity = 1.0 - win.solid_volume / win.free_volume;
    win.porosity = win.exact_porosity;
    exact_values.push_back(win.exact_porosity);
  }
  rep.exact_bulk_mean = mean(exact_values);
  rep.exact_bulk_std = sample_std(exact_values);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    CellPorosity& cp = rep.cells[k];
    cp.solid_volume = cell_solid[k];
    cp.porosity = cp.free_volume > 0 ? 1.0 - cp.solid_volume / cp.free_volume : 1.0;
  }

  // Monte Carlo windows, when selected: mc_points shared evenly by the windows.
  rep.bulk_mean = rep.exact_bulk_mean;
  rep.bulk_std = rep.exact_bulk_std;
  // Built only for the Monte Carlo parts.
  std::optional<porosity::SphereLocator> locator;
  if (rep.method == "mc" || options.wall_distance_profile_points > 0) locator.emplace(packing, kept);
  porosity::FreeSpace in_free;
  in_free.contains = [&](double x, double y) {
    const int k = index.locate(x, y);
    return k >= 0 && included[static_cast<std::size_t>(k)];
  };
  const WallSet walls = build_walls(scene);
  const double z_probe = 0.5 * (rep.bed_z_min + rep.bed_z_max);
  auto wall_distance = [&](double x, double y) {
    double dist = INFINITY;
    for (const Wall& wall : walls.walls) {
      if (std::holds_alternative<Floor>(wall)) continue;
      dist = std::min(dist, std::fabs(signed_distance(wall, Vec3(x, y, z_probe))));
    }
    return dist;
  };
  // Cells meet only at walls, except where plates start off the axis: there sectors also meet on
  // the plates' centre-lines continued to the axis.
  in_free.boundary_distance = [&](double x, double y) {
    double dist = wall_distance(x, y);
    const double inner = scene.plates.inner_radius;
    if (inner > 0)
      for (double a : scene.plates.angles) {
        const double u = std::clamp(x * std::cos(a) + y * std::sin(a), 0.0, inner);
        dist = std::min(dist, std::hypot(x - u * std::cos(a), y - u * std::sin(a)));
      }
    return dist;
  };
  if (rep.method == "mc") {
    const std::int64_t per_window = std::max<std::int64_t>(1, ap.mc_points / nw);
    std::vector<double> mc_values;
    double var_sum = 0.0;
    for (int w = 0; w < nw; ++w) {
      PorosityWindow& win = rep.windows[static_cast<std::size_t>(w)];
      const auto res = porosity::monte_carlo_porosity(*locator, in_free, R, win.z_min, win.z_max, per_window,
                                                      scene.seed * 1000003ULL + static_cast<std::uint64_t>(w));
      win.mc_porosity = res.porosity;
      win.mc_standard_error = res.standard_error;
      win.mc_points = res.points;
      win.porosity = res.porosity;
      mc_values.push_back(res.porosity);
      var_sum += res.standard_error * res.standard_error;
      rep.mc_points += res.points;
    }
    rep.mc_bulk_mean = mean(mc_values);
    rep.mc_bulk_std = sample_std(mc_values);
    rep.mc_standard_error = std::sqrt(var_sum) / nw;
    rep.bulk_mean = *rep.mc_bulk_mean;
    rep.bulk_std = *rep.mc_bulk_std;
  }

  // Radial profile over the bed span.
  rep.profile_bin = ap.profile_bin > 0 ? ap.profile_bin : d / 40;
  rep.profile = porosity::surface_profile(packing, kept, scene, rep.bed_z_min, rep.bed_z_max, rep.profile_bin);
  if (options.shell_profile) {
    std::vector<RegionCell> shell_cells;
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (included[k]) shell_cells.push_back(cells[k]);
    rep.shell_profile = porosity::shell_profile(packing, kept, shell_cells, R, rep.bed_z_min, rep.bed_z_max, rep.profile_bin);
  }
  if (options.window_profiles)
    for (const PorosityWindow& w : rep.windows)
      rep.window_profiles.push_back(porosity::surface_profile(packing, kept, scene, w.z_min, w.z_max, rep.profile_bin));
  if (options.wall_distance_profile_points > 0) {
    rep.wall_profile_bin = std::max(rep.profile_bin, d / 20);
    rep.wall_profile = porosity::wall_distance_profile(*locator, in_free, wall_distance, R, rep.bed_z_min, rep.bed_z_max,
                                                       rep.wall_profile_bin, R, options.wall_distance_profile_points,
                                                       scene.seed * 7919ULL + 17);
  }

  // Structure.
  if (options.structure) {
    StructureSummary st;
    std::vector<std::int32_t> refs;
    for (std::int32_t i : kept) {
      const double z = packing.centres(2, i);
      if (z >= rep.bed_z_min && z <= rep.bed_z_max) refs.push_back(i);
    }
    st.references = static_cast<std::int64_t>(refs.size());
    double free_area = 0.0;
    for (const RegionCell& c : cells) free_area += c.area;
    st.number_density = static_cast<double>(kept.size()) / (free_area * rep.level);
    st.rdf_bin = d / 50;
    const double level = rep.level;
    auto inside = [&](const Vec3& x) { return x.z() >= 0 && x.z() <= level && index.locate(x.x(), x.y()) >= 0; };
    st.rdf = porosity::radial_distribution(packing, refs, kept, st.number_density, 4 * d, st.rdf_bin, inside);
    const porosity::BondOrder bo = porosity::bond_order(packing, refs, kept, st.neighbour_cutoff);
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
    const std::vector<int> z = porosity::coordination_numbers(packing, refs, kept, st.contact_tolerance);
    for (int v : z) {
      if (static_cast<std::size_t>(v) >= st.coordination_histogram.size()) st.coordination_histogram.resize(static_cast<std::size_t>(v) + 1, 0);
      ++st.coordination_histogram[static_cast<std::size_t>(v)];
      st.mean_coordination += v;
    }
    if (!z.empty()) st.mean_coordination /= static_cast<double>(z.size());
    if (options.laguerre) {
      auto region_of = [&](const Vec3& x) { return x.z() < 0 || x.z() > level ? -1 : index.locate(x.x(), x.y()); };
      auto domain_distance = [&](const Vec3& x) {
        double dist = std::min(x.z(), level - x.z());
        for (const Wall& wall : walls.walls)
          if (!std::holds_alternative<Floor>(wall)) dist = std::min(dist, std::fabs(signed_distance(wall, x)));
        return dist;
      };
      const porosity::LaguerreResult lg = porosity::laguerre_analysis(
          packing, kept, refs, rep.bed_z_min, rep.bed_z_max, region_of, domain_distance, options.laguerre_clip_points,
          scene.seed * 31ULL + 5);
      st.laguerre = true;
      st.laguerre_cells = static_cast<std::int64_t>(refs.size());
      st.laguerre_hidden = lg.hidden;
      st.local_packing_fraction_histogram.assign(static_cast<std::size_t>(std::lround(1 / st.local_packing_fraction_bin)), 0);
      std::int64_t interior = 0;
      for (std::size_t a = 0; a < refs.size(); ++a) {
        const double phi = lg.local_packing_fraction[a];
        st.local_packing_fraction_mean += phi;
        if (lg.clipped[a]) ++st.laguerre_clipped;
        else {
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
    rep.structure = st;
  }

  // Correlations and permeability.
  rep.D_over_d = scene.container.diameter / d;
  rep.jeschar = porosity::jeschar_porosity(rep.D_over_d);
  rep.sonntag = porosity::sonntag_porosity(rep.D_over_d);
  rep.de_klerk = porosity::de_klerk_porosity(rep.D_over_d);
  const double ds = rep.sauter_diameter;
  double flow = 0.0, flow_corr = 0.0, area_sum = 0.0;
  for (CellPorosity& cp : rep.cells) {
    cp.gap = 2 * cp.cell.max_radius;
    cp.gap_over_d = cp.gap / d;
    if (cp.gap_over_d > 0) {
      cp.jeschar = porosity::jeschar_porosity(cp.gap_over_d);
      cp.sonntag = porosity::sonntag_porosity(cp.gap_over_d);
      cp.de_klerk = porosity::de_klerk_porosity(cp.gap_over_d);
    }
    if (!cp.accessible || cp.porosity >= 1.0 || cp.gap <= 0) continue;
    cp.permeability = porosity::wall_corrected_permeability(ds, cp.gap, cp.porosity);
    flow += cp.permeability * cp.cell.area;
    flow_corr += porosity::wall_corrected_permeability(ds, cp.gap, std::min(0.99, cp.de_klerk)) * cp.cell.area;
    area_sum += cp.cell.area;
  }
  rep.permeability = area_sum > 0 ? flow / area_sum : 0.0;
  rep.reference_source = options.reference_porosity ? "given" : "de_klerk";
  rep.reference_porosity = options.reference_porosity ? *options.reference_porosity : rep.de_klerk;
  rep.reference_permeability = porosity::wall_corrected_permeability(ds, 2 * R, rep.reference_porosity);
  const double container_area = M_PI * R * R;
  rep.flow_gain = flow / (rep.reference_permeability * container_area) - 1.0;
  rep.flow_gain_correlation =
      flow_corr / (porosity::wall_corrected_permeability(ds, 2 * R, rep.de_klerk) * container_area) - 1.0;
  return rep;
}

nlohmann::json to_json(const AnalysisReport& r) {
  using nlohmann::json;
  json por;
  por["method"] = r.method;
  por["level"] = r.level;
  por["bed"] = {{"z_min", r.bed_z_min}, {"z_max", r.bed_z_max}, {"floor_margin", r.floor_margin},
                {"column_width", r.column_width}, {"columns", r.columns},
                {"level_column_x", r.level_x}, {"level_column_y", r.level_y},
                {"definition", "level = lowest column top (columns 2 mean diameters wide); bed = 3 mean diameters above the floor "
                               "to level minus the largest radius; spheres centred above the level excluded"}};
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
                     {"permeability", c.permeability}});
  por["cells"] = cells;
  por["excluded_cells"] = r.excluded_cells;
  por["exclude_inaccessible"] = r.exclude_inaccessible;
  por["overlap"] = {{"total_volume", r.overlap_volume_total}, {"bed_volume", r.overlap_volume_bed},
                    {"max_depth", r.max_overlap}, {"subtracted", r.overlaps_subtracted}};
  por["profile"] = {{"method", "surface"}, {"reference", "outer wall"}, {"bin", r.profile_bin},
                    {"points", r.profile.size()}};
  if (!r.shell_profile.empty()) por["shell_profile"] = {{"method", "shell (exact)"}, {"bin", r.profile_bin}, {"points", r.shell_profile.size()}};
  if (!r.window_profiles.empty()) por["window_profiles"] = r.window_profiles.size();
  por["wall_profile"] = {{"method", "shell (Monte Carlo)"}, {"reference", "nearest wall"}, {"bin", r.wall_profile_bin},
                         {"points", r.wall_profile.size()}};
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

void write_wall_profile_csv(std::ostream& out, const AnalysisReport& r) {
  out << "distance_m,porosity,standard_error\n";
  out.precision(10);
  for (const porosity::WallDistanceBin& b : r.wall_profile) out << b.distance << ',' << b.porosity << ',' << b.standard_error << '\n';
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
  return porosity::line_plot_svg(x, y, {"Radial porosity profile (surface method)", "distance from outer wall [mm]", "porosity", 1e3});
}

std::string rdf_svg(const AnalysisReport& r) {
  std::vector<double> x, y;
  if (r.structure)
    for (const porosity::RdfBin& b : r.structure->rdf) {
      x.push_back(b.r / r.mean_diameter);
      y.push_back(b.g);
    }
  return porosity::line_plot_svg(x, y, {"Radial distribution function", "r / d", "g(r)", 1.0});
}

}  // namespace packbed
