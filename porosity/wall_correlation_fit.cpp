#include "porosity/wall_correlation_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/number_text.hpp"

namespace packbed::porosity {
namespace {

using Vector3 = Eigen::Vector3d;

Vector3 as_vector(const WallFitParameters& p) { return {p.eps_inf, p.A, p.B}; }
WallFitParameters as_parameters(const Vector3& v) { return {v(0), v(1), v(2)}; }

double sum_of_squares(const WallFitParameters& p, const std::vector<double>& x, const std::vector<double>& y) {
  double s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) s += std::pow(y[i] - wall_correlation(p, x[i]), 2);
  return s;
}

// d eps / d(eps_inf, A, B) at N.
Vector3 gradient(const WallFitParameters& p, double N) {
  const double e = std::exp(-p.B * N);
  return {1.0, e, -p.A * N * e};
}

// The Gauss–Newton normal equations at p: J^T J and J^T r, summed point by point (3 x 3, so no
// dynamic-size matrix is needed).
struct NormalEquations {
  Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
  Vector3 Jtr = Vector3::Zero();
};
NormalEquations normal_equations(const WallFitParameters& p, const std::vector<double>& x, const std::vector<double>& y) {
  NormalEquations n;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vector3 g = gradient(p, x[i]);
    n.JtJ += g * g.transpose();
    n.Jtr += g * (y[i] - wall_correlation(p, x[i]));
  }
  return n;
}

// For a fixed B the model is linear in eps_inf and A: the best pair by least squares, over a log grid
// of B. The profile has one minimum for data of this shape, so the best grid point starts
// Levenberg–Marquardt in its basin (a start at B = 0 would sit where A and B cannot be told apart).
WallFitParameters profile_start(const std::vector<double>& x, const std::vector<double>& y) {
  WallFitParameters best;
  double best_ssr = INFINITY;
  const double n = static_cast<double>(x.size());
  std::vector<double> e(x.size());
  for (int k = 0; k <= 240; ++k) {
    const double B = 1e-3 * std::pow(10.0, k / 60.0);  // 1e-3 .. 10
    // Straight-line regression of y on e = exp(-B x), in centred form (well conditioned even when
    // e hardly varies).
    double e_mean = 0, y_mean = 0;
    for (std::size_t i = 0; i < x.size(); ++i) e[i] = std::exp(-B * x[i]), e_mean += e[i], y_mean += y[i];
    e_mean /= n, y_mean /= n;
    double see = 0, sey = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double de = e[i] - e_mean;
      see += de * de, sey += de * (y[i] - y_mean);
    }
    if (!(see > 0)) continue;
    const double A = sey / see;
    const WallFitParameters p{y_mean - A * e_mean, A, B};
    const double ssr = sum_of_squares(p, x, y);
    if (ssr < best_ssr) best_ssr = ssr, best = p;
  }
  return best;
}

// Levenberg–Marquardt with Marquardt's diagonal scaling; stops when a step no longer changes the
// parameters in the last digits.
WallFitParameters levenberg_marquardt(WallFitParameters p, const std::vector<double>& x, const std::vector<double>& y,
                                      int& iterations) {
  double lambda = 1e-3, ssr = sum_of_squares(p, x, y);
  for (iterations = 0; iterations < 500; ++iterations) {
    const NormalEquations normal = normal_equations(p, x, y);
    const Eigen::Matrix3d& H = normal.JtJ;
    const Vector3& g = normal.Jtr;
    bool stepped = false;
    while (lambda < 1e12 && !stepped) {
      Eigen::Matrix3d A = H;
      A.diagonal() *= 1 + lambda;
      const Vector3 step = A.ldlt().solve(g);
      const WallFitParameters trial = as_parameters(as_vector(p) + step);
      const double trial_ssr = sum_of_squares(trial, x, y);
      if (std::isfinite(trial_ssr) && trial_ssr <= ssr) {
        const bool converged = step.norm() <= 1e-14 * (as_vector(p).norm() + 1e-14) || ssr - trial_ssr <= 1e-30;
        p = trial;
        ssr = trial_ssr;
        lambda = std::max(lambda / 10, 1e-12);
        stepped = true;
        if (converged) return p;
      } else {
        lambda *= 10;
      }
    }
    if (!stepped) return p;  // no step lowers the sum any more: at the optimum to machine precision
  }
  return p;
}

}  // namespace

double wall_correlation(const WallFitParameters& p, double N) { return p.eps_inf + p.A * std::exp(-p.B * N); }

WallFitSelection select_wall_fit_points(const std::vector<WallFitPoint>& candidates, double max_gap_over_d) {
  WallFitSelection s;
  for (const WallFitPoint& c : candidates) {
    std::string reason;
    if (!c.not_packed.empty()) reason = "not packed: " + c.not_packed;
    else if (c.inserts == 0) reason = "no inserts (the correlation is of systems with inserts)";
    else if (!(c.gap_over_d <= max_gap_over_d))
      reason = "D'/d = " + number_text(c.gap_over_d, 4) + " above " + number_text(max_gap_over_d);
    else if (c.ordered.value_or(false))
      reason = "ordered: crystal-like fraction " + number_text(c.crystal_fraction, 3) + " (q6 bond order)";
    if (reason.empty()) s.used.push_back(c);
    else s.left_out.push_back({c, reason});
  }
  return s;
}

std::optional<double> r_squared(const WallFitParameters& p, const std::vector<double>& x, const std::vector<double>& y) {
  if (y.empty()) return std::nullopt;
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double sst = 0;
  for (double v : y) sst += (v - mean) * (v - mean);
  if (!(sst > 0)) return std::nullopt;
  return 1 - sum_of_squares(p, x, y) / sst;
}

WallFit fit_wall_correlation(const WallFitSelection& points) {
  WallFit fit;
  fit.points = points;
  std::vector<double> x, y;
  for (const WallFitPoint& p : points.used) x.push_back(p.gap_over_d), y.push_back(p.porosity);
  const std::size_t n = x.size();
  if (n < static_cast<std::size_t>(kWallFitMinPoints)) {
    fit.error = std::to_string(n) + " usable design" + (n == 1 ? "" : "s") + " (with inserts, D'/d <= " +
                number_text(kWallFitMaxGapOverD) + ", not ordered); the fit of 3 parameters needs at least " +
                std::to_string(kWallFitMinPoints);
    return fit;
  }
  if (std::set<double>(x.begin(), x.end()).size() < 3) {
    fit.error = "the usable designs span fewer than 3 distinct D'/d: eps_inf, A and B cannot be told apart";
    return fit;
  }
  fit.value = levenberg_marquardt(profile_start(x, y), x, y, fit.iterations);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal_equations(fit.value, x, y).JtJ);
  if (!lu.isInvertible()) {
    fit.error = "the curve is flat over the usable designs (A exp(-B N) vanishes): B is not determined";
    return fit;
  }
  const double s2 = sum_of_squares(fit.value, x, y) / static_cast<double>(n - kWallFitParameters);
  fit.covariance = s2 * lu.inverse();
  fit.standard_error = as_parameters(fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt());
  fit.residual_std = std::sqrt(s2);
  fit.r_squared = r_squared(fit.value, x, y);
  fit.gap_over_d_min = *std::min_element(x.begin(), x.end());
  fit.gap_over_d_max = *std::max_element(x.begin(), x.end());
  fit.ok = true;
  return fit;
}

double wall_correlation_standard_error(const WallFit& fit, double N) {
  const Vector3 g = gradient(fit.value, N);
  return std::sqrt(std::max(0.0, g.dot(fit.covariance * g)));
}

}  // namespace packbed::porosity
