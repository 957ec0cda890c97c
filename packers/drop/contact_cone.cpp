#include "packers/drop/contact_cone.hpp"

#include <Eigen/Dense>

namespace packbed::drop {
namespace {

// Tries active set S; on success fills `out`.
bool try_set(const std::vector<Vec3>& n, const int* S, int k, double eps, ConeProjection& out) {
  const Vec3 up = Vec3::UnitZ();
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  Vec3 v = -up;
  if (k == 1) {
    mu[0] = n[S[0]].dot(up);
    v = -up + mu[0] * n[S[0]];
  } else if (k == 2) {
    const double c = n[S[0]].dot(n[S[1]]), det = 1 - c * c;
    if (det < 1e-12) return false;
    const double b0 = n[S[0]].dot(up), b1 = n[S[1]].dot(up);
    mu[0] = (b0 - c * b1) / det;
    mu[1] = (b1 - c * b0) / det;
    v = -up + mu[0] * n[S[0]] + mu[1] * n[S[1]];
  } else if (k == 3) {
    Eigen::Matrix3d N;
    N << n[S[0]], n[S[1]], n[S[2]];
    const double det = N.determinant();
    if (std::abs(det) < 1e-9) return false;
    mu = N.inverse() * up;
    v = Vec3::Zero();
  }
  // Strictly positive multipliers: a triple with a vanishing one (a sphere in a square pocket
  // touches four, "up" lies on a face of every triple) is left to the pair that balances gravity,
  // whose caller checks whether the other contacts block both ways down its groove.
  for (int a = 0; a < k; ++a)
    if (!(mu[a] > eps)) return false;
  // Within 1e-9 rad of balance counts as balanced: the direction of so small a residual is noise,
  // and the caller resolves such equilibria explicitly (stable or which way down).
  const double vn = v.norm();
  if (vn < 1e-9) v = Vec3::Zero();
  // Complementarity: the motion must not push into any contact left inactive (by direction).
  if (vn >= 1e-9)
    for (int j = 0; j < static_cast<int>(n.size()); ++j) {
      bool in = false;
      for (int a = 0; a < k; ++a) in = in || S[a] == j;
      if (!in && n[j].dot(v) < -eps * vn) return false;
    }
  out.active.assign(S, S + k);
  out.multipliers.assign(mu.data(), mu.data() + k);
  out.direction = v;
  return true;
}

}  // namespace

ConeProjection project_gravity(const std::vector<Vec3>& normals, double eps) {
  ConeProjection out;
  const int m = static_cast<int>(normals.size());
  int S[3] = {0, 0, 0};
  if (try_set(normals, S, 0, eps, out)) return out;
  for (int a = 0; a < m; ++a) {
    S[0] = a;
    if (try_set(normals, S, 1, eps, out)) return out;
  }
  ConeProjection two;
  bool have_two = false;
  for (int a = 0; a < m && !have_two; ++a)
    for (int b = a + 1; b < m && !have_two; ++b) {
      S[0] = a; S[1] = b;
      have_two = try_set(normals, S, 2, eps, two);
    }
  // A pair that balances gravity exactly may be part of a rest on three (pocket); prefer that.
  if (have_two && !two.at_rest()) return two;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b)
      for (int c = b + 1; c < m; ++c) {
        S[0] = a; S[1] = b; S[2] = c;
        if (try_set(normals, S, 3, eps, out)) return out;
      }
  if (have_two) return two;  // a two-support equilibrium: the caller decides if it is stable
  // No consistent set within tolerance (nearly dependent normals): the best single support that
  // holds, else free fall. Reported as a rest only by the 3-set branch above.
  out.active.clear();
  out.multipliers.clear();
  double best = eps;
  int arg = -1;
  for (int a = 0; a < m; ++a)
    if (normals[a].z() > best) { best = normals[a].z(); arg = a; }
  if (arg >= 0) {
    out.active = {arg};
    out.multipliers = {best};
    out.direction = -Vec3::UnitZ() + best * normals[arg];
  } else {
    out.direction = -Vec3::UnitZ();
  }
  return out;
}

}  // namespace packbed::drop
