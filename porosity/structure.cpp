#include "porosity/structure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/cell_grid.hpp"

namespace packbed::porosity {
namespace {

CellGrid grid_of(const Packing& packing, const std::vector<std::int32_t>& ids, double cell) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::int32_t i : ids) {
    lo = lo.cwiseMin(packing.centres.col(i));
    hi = hi.cwiseMax(packing.centres.col(i));
  }
  if (ids.empty()) lo = hi = Vec3::Zero();
  CellGrid g(lo, hi + Vec3::Constant(1e-12), cell);
  for (std::int32_t i : ids) g.insert(i, packing.centres.col(i));
  return g;
}

// Y_lm(u) for m = 0..l of a unit vector, from P_l^m(z)/sin^m(theta) by the standard recurrences
// times (x + i y)^m: no trigonometric calls. Condon–Shortley phase included.
template <int L>
void spherical_harmonics(const Vec3& u, std::array<std::complex<double>, L + 1>& y) {
  const double z = u.z();
  std::complex<double> w(1.0, 0.0);
  const std::complex<double> xy(u.x(), u.y());
  for (int m = 0; m <= L; ++m) {
    // P~_m^m = (-1)^m (2m-1)!!, P~_{m+1}^m = z (2m+1) P~_m^m, then upward in l.
    double pmm = 1.0;
    for (int k = 1; k <= m; ++k) pmm *= -(2.0 * k - 1);
    double p_lm;
    if (L == m) {
      p_lm = pmm;
    } else {
      double p0 = pmm, p1 = z * (2 * m + 1) * pmm;
      for (int l = m + 2; l <= L; ++l) {
        const double p2 = ((2 * l - 1) * z * p1 - (l + m - 1) * p0) / (l - m);
        p0 = p1;
        p1 = p2;
      }
      p_lm = p1;
    }
    double ratio = 1.0;  // (l-m)!/(l+m)!
    for (int k = L - m + 1; k <= L + m; ++k) ratio /= k;
    const double norm = std::sqrt((2 * L + 1) / (4 * M_PI) * ratio);
    y[static_cast<std::size_t>(m)] = norm * p_lm * w;
    w *= xy;
  }
}

template <int L>
double q_from(const std::array<std::complex<double>, L + 1>& q) {
  double s = std::norm(q[0]);
  for (int m = 1; m <= L; ++m) s += 2 * std::norm(q[static_cast<std::size_t>(m)]);
  return std::sqrt(4 * M_PI / (2 * L + 1) * s);
}

template <int L>
double dot(const std::array<std::complex<double>, L + 1>& a, const std::array<std::complex<double>, L + 1>& b) {
  double s = (a[0] * std::conj(b[0])).real();
  for (int m = 1; m <= L; ++m) s += 2 * (a[static_cast<std::size_t>(m)] * std::conj(b[static_cast<std::size_t>(m)])).real();
  return s;
}

}  // namespace

std::vector<RdfBin> radial_distribution(const Packing& packing, const std::vector<std::int32_t>& references,
                                        const std::vector<std::int32_t>& neighbours, double number_density,
                                        double r_max, double bin, const std::function<bool(const Vec3&)>& inside) {
  const int nb = std::max(1, static_cast<int>(std::floor(r_max / bin)));
  std::vector<double> counts(static_cast<std::size_t>(nb), 0.0);
  if (references.empty() || neighbours.empty() || number_density <= 0) return {};
  const CellGrid grid = grid_of(packing, neighbours, r_max / 2);
  const int nr = static_cast<int>(references.size());
#pragma omp parallel
  {
    std::vector<double> local(static_cast<std::size_t>(nb), 0.0);
#pragma omp for schedule(static)
    for (int a = 0; a < nr; ++a) {
      const std::int32_t i = references[static_cast<std::size_t>(a)];
      const Vec3 xi = packing.centres.col(i);
      grid.for_each_candidate(xi, r_max, [&](std::int32_t j) {
        if (j == i) return;
        const double d = (packing.centres.col(j) - xi).norm();
        const int k = static_cast<int>(d / bin);
        if (k < nb) local[static_cast<std::size_t>(k)] += 1.0;
      });
    }
#pragma omp critical
    for (int k = 0; k < nb; ++k) counts[static_cast<std::size_t>(k)] += local[static_cast<std::size_t>(k)];
  }
  // Shell fraction inside the domain on a Fibonacci sphere of directions, for up to 400 references
  // picked at a fixed stride (deterministic). The fraction varies slowly with r, so it is measured
  // at up to 48 radii and interpolated linearly.
  const int n_dir = 128;
  std::vector<Vec3> dirs;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int k = 0; k < n_dir; ++k) {
    const double z = 1 - (2 * k + 1.0) / n_dir, s = std::sqrt(1 - z * z);
    dirs.emplace_back(s * std::cos(golden * k), s * std::sin(golden * k), z);
  }
  const int n_probe = std::min(nb, 48);
  std::vector<double> probe_r(static_cast<std::size_t>(n_probe)), probe_f(static_cast<std::size_t>(n_probe), 0.0);
  for (int q = 0; q < n_probe; ++q)
    probe_r[static_cast<std::size_t>(q)] = n_probe == 1 ? 0.5 * bin : (0.5 + q * (nb - 1.0) / (n_probe - 1)) * bin;
  const int stride = std::max(1, nr / 400);
  int samples = 0;
  for (int a = 0; a < nr; a += stride) ++samples;
#pragma omp parallel for schedule(static)
  for (int q = 0; q < n_probe; ++q) {
    const double r = probe_r[static_cast<std::size_t>(q)];
    int in = 0;
    for (int a = 0; a < nr; a += stride) {
      const Vec3 xi = packing.centres.col(references[static_cast<std::size_t>(a)]);
      for (const Vec3& u : dirs) in += inside(xi + r * u) ? 1 : 0;
    }
    probe_f[static_cast<std::size_t>(q)] = static_cast<double>(in) / (static_cast<double>(n_dir) * samples);
  }
  std::vector<double> fraction(static_cast<std::size_t>(nb), 0.0);
  for (int k = 0; k < nb; ++k) {
    const double r = (k + 0.5) * bin;
    auto it = std::lower_bound(probe_r.begin(), probe_r.end(), r);
    if (it == probe_r.begin()) fraction[static_cast<std::size_t>(k)] = probe_f.front();
    else if (it == probe_r.end()) fraction[static_cast<std::size_t>(k)] = probe_f.back();
    else {
      const std::size_t q = static_cast<std::size_t>(it - probe_r.begin());
      const double t = (r - probe_r[q - 1]) / (probe_r[q] - probe_r[q - 1]);
      fraction[static_cast<std::size_t>(k)] = (1 - t) * probe_f[q - 1] + t * probe_f[q];
    }
  }
  std::vector<RdfBin> out;
  for (int k = 0; k < nb; ++k) {
    const double r0 = k * bin, r1 = r0 + bin;
    const double shell = 4.0 / 3.0 * M_PI * (r1 * r1 * r1 - r0 * r0 * r0);
    const double f = fraction[static_cast<std::size_t>(k)];
    const double expected = nr * number_density * shell * f;
    out.push_back({(k + 0.5) * bin, expected > 0 ? counts[static_cast<std::size_t>(k)] / expected : 0.0});
  }
  return out;
}

BondOrder bond_order(const Packing& packing, const std::vector<std::int32_t>& references,
                     const std::vector<std::int32_t>& neighbours, double cutoff_factor) {
  BondOrder out;
  if (neighbours.empty()) return out;
  double r_max = 0.0;
  for (std::int32_t i : neighbours) r_max = std::max(r_max, packing.radii[i]);
  const double reach = cutoff_factor * 2 * r_max;
  const CellGrid grid = grid_of(packing, neighbours, reach);
  // q_lm for the references and for their neighbours (needed for the solid-bond test).
  std::vector<std::int32_t> involved = references;
  std::vector<char> is_involved(packing.size(), 0);
  for (std::int32_t i : references) is_involved[static_cast<std::size_t>(i)] = 1;
  auto for_each_bond = [&](std::int32_t i, auto&& f) {
    const Vec3 xi = packing.centres.col(i);
    grid.for_each_candidate(xi, reach, [&](std::int32_t j) {
      if (j == i) return;
      const Vec3 d = packing.centres.col(j) - xi;
      const double cut = cutoff_factor * (packing.radii[i] + packing.radii[j]);
      const double n2 = d.squaredNorm();
      if (n2 < cut * cut && n2 > 0) f(j, d / std::sqrt(n2));
    });
  };
  for (std::int32_t i : references)
    for_each_bond(i, [&](std::int32_t j, const Vec3&) {
      if (!is_involved[static_cast<std::size_t>(j)]) {
        is_involved[static_cast<std::size_t>(j)] = 1;
        involved.push_back(j);
      }
    });
  std::vector<int> slot(packing.size(), -1);
  for (std::size_t k = 0; k < involved.size(); ++k) slot[static_cast<std::size_t>(involved[k])] = static_cast<int>(k);
  std::vector<std::array<std::complex<double>, 7>> q6m(involved.size());
  std::vector<double> q4v(involved.size(), 0.0), q6v(involved.size(), 0.0);
  std::vector<int> bonds(involved.size(), 0);
  const int ni = static_cast<int>(involved.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ni; ++k) {
    std::array<std::complex<double>, 5> s4{};
    std::array<std::complex<double>, 7> s6{};
    int n = 0;
    for_each_bond(involved[static_cast<std::size_t>(k)], [&](std::int32_t, const Vec3& u) {
      std::array<std::complex<double>, 5> y4;
      std::array<std::complex<double>, 7> y6;
      spherical_harmonics<4>(u, y4);
      spherical_harmonics<6>(u, y6);
      for (int m = 0; m <= 4; ++m) s4[static_cast<std::size_t>(m)] += y4[static_cast<std::size_t>(m)];
      for (int m = 0; m <= 6; ++m) s6[static_cast<std::size_t>(m)] += y6[static_cast<std::size_t>(m)];
      ++n;
    });
    if (n > 0) {
      for (auto& v : s4) v /= n;
      for (auto& v : s6) v /= n;
    }
    q6m[static_cast<std::size_t>(k)] = s6;
    q4v[static_cast<std::size_t>(k)] = q_from<4>(s4);
    q6v[static_cast<std::size_t>(k)] = q_from<6>(s6);
    bonds[static_cast<std::size_t>(k)] = n;
  }
  const std::size_t nr = references.size();
  out.q4.resize(nr);
  out.q6.resize(nr);
  out.neighbours.resize(nr);
  out.solid_bonds.assign(nr, 0);
  out.crystal_like.assign(nr, 0);
  for (std::size_t a = 0; a < nr; ++a) {
    const std::int32_t i = references[a];
    const int si = slot[static_cast<std::size_t>(i)];
    out.q4[a] = q4v[static_cast<std::size_t>(si)];
    out.q6[a] = q6v[static_cast<std::size_t>(si)];
    out.neighbours[a] = bonds[static_cast<std::size_t>(si)];
    const auto& qi = q6m[static_cast<std::size_t>(si)];
    const double ni_norm = std::sqrt(dot<6>(qi, qi));
    int solid = 0;
    for_each_bond(i, [&](std::int32_t j, const Vec3&) {
      const auto& qj = q6m[static_cast<std::size_t>(slot[static_cast<std::size_t>(j)])];
      const double nj_norm = std::sqrt(dot<6>(qj, qj));
      if (ni_norm > 0 && nj_norm > 0 && dot<6>(qi, qj) / (ni_norm * nj_norm) > 0.7) ++solid;
    });
    out.solid_bonds[a] = solid;
    out.crystal_like[a] = solid >= 7 ? 1 : 0;
  }
  return out;
}

std::vector<int> coordination_numbers(const Packing& packing, const std::vector<std::int32_t>& references,
                                      const std::vector<std::int32_t>& neighbours, double tolerance) {
  std::vector<int> z(references.size(), 0);
  if (neighbours.empty()) return z;
  double r_max = 0.0;
  for (std::int32_t i : neighbours) r_max = std::max(r_max, packing.radii[i]);
  const double reach = 2 * r_max * (1 + tolerance);
  const CellGrid grid = grid_of(packing, neighbours, reach);
  const int nr = static_cast<int>(references.size());
#pragma omp parallel for schedule(static)
  for (int a = 0; a < nr; ++a) {
    const std::int32_t i = references[static_cast<std::size_t>(a)];
    const Vec3 xi = packing.centres.col(i);
    int n = 0;
    grid.for_each_candidate(xi, reach, [&](std::int32_t j) {
      if (j == i) return;
      const double cut = (packing.radii[i] + packing.radii[j]) * (1 + tolerance);
      if ((packing.centres.col(j) - xi).squaredNorm() <= cut * cut) ++n;
    });
    z[static_cast<std::size_t>(a)] = n;
  }
  return z;
}

}  // namespace packbed::porosity
