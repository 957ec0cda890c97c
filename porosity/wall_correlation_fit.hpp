#pragma once
// The paper's wall correlation fitted to a sweep: De Klerk's form eps = eps_inf + A exp(-B N), N = D'/d,
// over the designs with inserts, D'/d <= 8, ordered beds left out (their porosity drops far below any
// smooth curve). Non-linear least squares on the three parameters; standard errors from the Jacobian
// at the optimum, s^2 (J^T J)^-1 with s^2 = SSR / (n - 3).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace packbed::porosity {

// The paper's limits: systems with inserts, D'/d up to 8.
inline constexpr double kWallFitMaxGapOverD = 8.0;
inline constexpr int kWallFitParameters = 3;
// Fewer points than parameters + 1 leave no degree of freedom for the standard errors.
inline constexpr int kWallFitMinPoints = kWallFitParameters + 1;

struct WallFitPoint {
  std::string design;              // "i3_p8"
  int inserts = 0;
  double gap_over_d = 0.0;         // N = D'/d
  double porosity = 0.0;
  std::optional<bool> ordered;     // the structure analysis' order flag (empty: not analysed)
  double crystal_fraction = 0.0;
  std::string not_packed;          // non-empty: why the design has no porosity
};

struct LeftOutPoint {
  WallFitPoint point;
  std::string reason;
};

struct WallFitSelection {
  std::vector<WallFitPoint> used;
  std::vector<LeftOutPoint> left_out;
};

// The paper's rules, in order: packed, with inserts, D'/d <= max_gap_over_d, not ordered.
WallFitSelection select_wall_fit_points(const std::vector<WallFitPoint>& candidates,
                                        double max_gap_over_d = kWallFitMaxGapOverD);

struct WallFitParameters {
  double eps_inf = 0.0, A = 0.0, B = 0.0;
};

// eps_inf + A exp(-B N).
double wall_correlation(const WallFitParameters& p, double gap_over_d);

struct WallFit {
  bool ok = false;
  std::string error;                 // why there is no fit (too few points, degenerate)
  WallFitParameters value, standard_error;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // order eps_inf, A, B
  std::optional<double> r_squared;   // empty when the porosities are all equal
  double residual_std = 0.0;         // s = sqrt(SSR / (n - 3))
  int iterations = 0;
  double gap_over_d_min = 0.0, gap_over_d_max = 0.0;  // of the points used
  WallFitSelection points;
};

// Least squares on the selected points. A profile over B (for fixed B the model is linear in eps_inf
// and A) gives the start, Levenberg–Marquardt the optimum. ok = false with the reason when there are
// fewer than kWallFitMinPoints points or fewer than 3 distinct D'/d.
WallFit fit_wall_correlation(const WallFitSelection& points);

// 1 - SSR / SST over (x, y) against the fitted curve; empty when SST = 0.
std::optional<double> r_squared(const WallFitParameters& p, const std::vector<double>& x, const std::vector<double>& y);

// The standard error of the fitted curve at N: sqrt(g^T C g), g the gradient in the parameters.
double wall_correlation_standard_error(const WallFit& fit, double gap_over_d);

}  // namespace packbed::porosity
