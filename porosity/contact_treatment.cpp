#include "porosity/contact_treatment.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/cell_grid.hpp"
#include "geometry/wall.hpp"
#include "porosity/structure_summary.hpp"

namespace packbed::porosity {
namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

struct Pair {
  std::int32_t i, j;
  double distance;
};

// Every pair whose gap (distance - r_i - r_j) is below gap_of(r_i, r_j). The grid spans the centres'
// box cut to the container (a stray sphere far away is clamped into a boundary cell, still found).
template <class GapOf>
std::vector<Pair> pairs_closer_than(const Packing& p, const WallSet& walls, double max_gap, GapOf gap_of) {
  std::vector<Pair> out;
  if (p.size() < 2) return out;
  const double r_max = p.radii.maxCoeff(), reach = 2 * r_max + max_gap;
  const Vec3 box_lo(-walls.radius, -walls.radius, 0.0), box_hi(walls.radius, walls.radius, walls.height);
  const Vec3 lo = p.centres.rowwise().minCoeff().cwiseMax(box_lo - Vec3::Constant(reach));
  const Vec3 hi = p.centres.rowwise().maxCoeff().cwiseMin(box_hi + Vec3::Constant(reach));
  CellGrid grid(lo, hi.cwiseMax(lo) + Vec3::Constant(1e-12), reach);
  const auto n = static_cast<std::int32_t>(p.size());
  for (std::int32_t i = 0; i < n; ++i) grid.insert(i, p.centres.col(i));
  for (std::int32_t i = 0; i < n; ++i) {
    const Vec3 xi = p.centres.col(i);
    std::vector<Pair> found;
    grid.for_each_candidate(xi, reach, [&](std::int32_t j) {
      if (j <= i) return;
      const double d = (p.centres.col(j) - xi).norm();
      if (d > 0 && d - p.radii[i] - p.radii[j] < gap_of(p.radii[i], p.radii[j])) found.push_back({i, j, d});
    });
    // Grid order depends on the cell layout; sorted, the output depends on the packing alone.
    std::sort(found.begin(), found.end(), [](const Pair& a, const Pair& b) { return a.j < b.j; });
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

// Distance from centre i to the radical plane of the pair (where a contact's point lies).
double radical_distance(double ri, double rj, double d) { return (d * d + ri * ri - rj * rj) / (2 * d); }

// Changes of one treatment, split into the bed span and the rest.
struct Tally {
  double z_min, z_max;
  TreatmentEffect effect;
  void add(double z, double volume) {
    if (z >= z_min && z <= z_max) effect.volume_change += volume;
  }
};

void shrink(TreatedBed& bed, double f, Tally& tally) {
  const double kept = std::pow(1 - f, 3);
  for (Eigen::Index i = 0; i < bed.spheres.radii.size(); ++i) {
    tally.add(bed.spheres.centres(2, i), -sphere_volume(bed.spheres.radii[i]) * (1 - kept));
    bed.spheres.radii[i] *= 1 - f;
    ++tally.effect.applied;
  }
}

// Cuts sphere i by the plane normal . x <= normal . c_i + keep (keep: distance of the flat face from
// the centre); returns false when the plane passes behind the centre (too deep to flatten).
bool cut_cap(TreatedBed& bed, std::int32_t i, const Vec3& normal, double keep, double z, Tally& tally) {
  const double r = bed.spheres.radii[i];
  if (keep >= r) return true;  // this sphere's surface is already far enough
  if (keep <= 0) return false;
  const Vec3 c = bed.spheres.centres.col(i);
  bed.cuts[i].push_back({normal, normal.dot(c) + keep});
  tally.add(z, -cap_volume(r, r - keep));
  ++tally.effect.applied;
  return true;
}

void caps(TreatedBed& bed, const WallSet& walls, double h, Tally& tally) {
  const Packing& p = bed.spheres;
  auto gap_of = [h](double ri, double rj) { return h * 2 * std::min(ri, rj); };
  for (const Pair& pr : pairs_closer_than(p, walls, h * 2 * p.radii.maxCoeff(), gap_of)) {
    const double ri = p.radii[pr.i], rj = p.radii[pr.j], gap = gap_of(ri, rj);
    const Vec3 ci = p.centres.col(pr.i), e = (p.centres.col(pr.j) - ci) / pr.distance;
    const double xi = radical_distance(ri, rj, pr.distance), xj = pr.distance - xi;
    const double z = ci.z() + xi * e.z();
    const bool ok_i = cut_cap(bed, pr.i, e, xi - gap / 2, z, tally);
    const bool ok_j = cut_cap(bed, pr.j, -e, xj - gap / 2, z, tally);
    if (!ok_i || !ok_j) ++tally.effect.skipped;
  }
  for (Eigen::Index i = 0; i < p.radii.size(); ++i) {
    const Vec3 c = p.centres.col(i);
    const double r = p.radii[i], gap = h * 2 * r;
    for (const Wall& w : walls.walls) {
      const WallPoint wp = closest_point(w, c);
      if (wp.distance - r >= gap) continue;
      // The flat face parallel to the wall's tangent plane, `gap` from the wall.
      if (!cut_cap(bed, static_cast<std::int32_t>(i), -wp.normal, wp.distance - gap, c.z(), tally))
        ++tally.effect.skipped;
    }
  }
}

void bridges(TreatedBed& bed, const Packing& packed, const WallSet& walls, double relative, Tally& tally) {
  const double tol = StructureSummary{}.contact_tolerance;
  auto gap_of = [tol](double ri, double rj) { return tol * (ri + rj); };
  for (const Pair& pr : pairs_closer_than(packed, walls, tol * 2 * packed.radii.maxCoeff(), gap_of)) {
    const double b = relative * std::min(packed.radii[pr.i], packed.radii[pr.j]);
    const double ri = bed.spheres.radii[pr.i], rj = bed.spheres.radii[pr.j];
    const Vec3 ci = bed.spheres.centres.col(pr.i), cj = bed.spheres.centres.col(pr.j);
    const double z = ci.z() + radical_distance(ri, rj, pr.distance) * (cj.z() - ci.z()) / pr.distance;
    bed.bridges.push_back({pr.i, pr.j, ci, cj, b});
    tally.add(z, bridge_added_volume(ri, rj, pr.distance, b));
    ++tally.effect.applied;
  }
}

}  // namespace

double cap_volume(double r, double h) { return M_PI * h * h * (3 * r - h) / 3; }

double bridge_added_volume(double ri, double rj, double d, double b) {
  // Over rings of radius rho <= b around the axis, the length outside both spheres is
  // d - sqrt(ri^2 - rho^2) - sqrt(rj^2 - rho^2) where positive: from the lens circle radius a (0 when
  // the spheres do not overlap) out to b.
  double a2 = 0.0;
  if (d < ri + rj) {
    const double xi = radical_distance(ri, rj, d);
    a2 = std::max(0.0, ri * ri - xi * xi);
  }
  const double b2 = b * b;
  if (b2 <= a2) return 0.0;
  auto inside = [&](double r) { return 2 * M_PI / 3 * (std::pow(r * r - a2, 1.5) - std::pow(r * r - b2, 1.5)); };
  return M_PI * (b2 - a2) * d - inside(ri) - inside(rj);
}

TreatedBed treat_contacts(const Packing& packing, const WallSet& walls, const AnalysisReport& analysis,
                          const ContactTreatment& treatment) {
  TreatedBed bed;
  bed.spheres = packing;
  bed.cuts.assign(packing.size(), {});
  bed.porosity = analysis.bulk_mean;
  for (Eigen::Index i = 0; i < packing.radii.size(); ++i) {
    const double z = packing.centres(2, i);
    if (z >= analysis.bed_z_min && z <= analysis.bed_z_max) bed.span_sphere_volume += sphere_volume(packing.radii[i]);
  }
  auto run = [&](const char* name, double parameter, auto&& apply) {
    if (parameter <= 0) return;
    Tally tally{analysis.bed_z_min, analysis.bed_z_max, {name, parameter}};
    apply(tally);
    tally.effect.porosity_change = -(1 - bed.porosity) * tally.effect.volume_change / bed.span_sphere_volume;
    bed.effects.push_back(tally.effect);
  };
  run("shrink", treatment.shrink, [&](Tally& t) { shrink(bed, treatment.shrink, t); });
  run("caps", treatment.caps, [&](Tally& t) { caps(bed, walls, treatment.caps, t); });
  run("bridges", treatment.bridges, [&](Tally& t) { bridges(bed, packing, walls, treatment.bridges, t); });
  bed.treated_porosity = bed.porosity;
  for (const TreatmentEffect& e : bed.effects) bed.treated_porosity += e.porosity_change;
  return bed;
}

}  // namespace packbed::porosity
