// The wall correlation fit (eps = eps_inf + A exp(-B N)): recovers known parameters from exact and
// noisy points, R^2 against hand values, the paper's point selection, and what too few points say.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "porosity/cell_gap.hpp"
#include "porosity/wall_correlation_fit.hpp"

using namespace packbed::porosity;

namespace {

const WallFitParameters kTrue{0.39, 0.35, 0.39};  // De Klerk's constants

WallFitPoint point(int inserts, double N, double porosity, std::optional<bool> ordered = false) {
  WallFitPoint p;
  p.design = "i" + std::to_string(inserts) + "_p0";
  p.inserts = inserts;
  p.gap_over_d = N;
  p.porosity = porosity;
  p.ordered = ordered;
  return p;
}

}  // namespace

TEST_CASE("wall fit: exact points give back the parameters to 1e-8", "[unit]") {
  WallFitSelection s;
  for (int k = 0; k < 8; ++k) {
    const double N = 1.2 + 0.9 * k;
    s.used.push_back(point(k + 1, N, wall_correlation(kTrue, N)));
  }
  const WallFit fit = fit_wall_correlation(s);
  REQUIRE(fit.ok);
  CHECK(std::abs(fit.value.eps_inf - kTrue.eps_inf) < 1e-8);
  CHECK(std::abs(fit.value.A - kTrue.A) < 1e-8);
  CHECK(std::abs(fit.value.B - kTrue.B) < 1e-8);
  CHECK(*fit.r_squared == Approx(1.0).margin(1e-12));
  CHECK(fit.standard_error.B < 1e-8);
  CHECK(fit.gap_over_d_min == Approx(1.2));
  CHECK(fit.gap_over_d_max == Approx(1.2 + 0.9 * 7));
}

TEST_CASE("wall fit: noisy points give the parameters within 3 standard errors", "[unit]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.004);
  WallFitSelection s;
  for (int k = 0; k < 24; ++k) {
    const double N = 1.0 + 0.3 * k;
    s.used.push_back(point(1 + k % 7, N, wall_correlation(kTrue, N) + noise(rng)));
  }
  const WallFit fit = fit_wall_correlation(s);
  REQUIRE(fit.ok);
  CHECK(fit.standard_error.eps_inf > 0);
  CHECK(std::abs(fit.value.eps_inf - kTrue.eps_inf) < 3 * fit.standard_error.eps_inf);
  CHECK(std::abs(fit.value.A - kTrue.A) < 3 * fit.standard_error.A);
  CHECK(std::abs(fit.value.B - kTrue.B) < 3 * fit.standard_error.B);
  CHECK(fit.residual_std == Approx(0.004).epsilon(0.4));
  // The curve's own standard error: smallest inside the data, and it grows beyond them.
  CHECK(wall_correlation_standard_error(fit, 4.0) < wall_correlation_standard_error(fit, 20.0));
}

TEST_CASE("wall fit: R^2 against hand values", "[unit]") {
  const WallFitParameters flat{0.4, 0.0, 1.0};  // eps = 0.4 everywhere
  // y = 0.3, 0.5: mean 0.4, SST = 0.02, SSR = 0.02 -> 0.
  CHECK(*r_squared(flat, {1, 2}, {0.3, 0.5}) == Approx(0.0).margin(1e-12));
  // y = 0.4, 0.6: mean 0.5, SST = 0.02, SSR = 0.04 -> -1.
  CHECK(*r_squared(flat, {1, 2}, {0.4, 0.6}) == Approx(-1.0));
  // y = 0.45, 0.5, 0.4, 0.3 against 0.4: SSR = 0.0025 + 0.01 + 0 + 0.01 = 0.0225; mean 0.4125,
  // SST = 0.00140625 + 0.00765625 + 0.00015625 + 0.01265625 = 0.021875.
  CHECK(*r_squared(flat, {1, 2, 3, 4}, {0.45, 0.5, 0.4, 0.3}) == Approx(1 - 0.0225 / 0.021875));
  CHECK_FALSE(r_squared(flat, {1, 2}, {0.4, 0.4}));  // SST = 0: undefined
}

TEST_CASE("wall fit: ordered, wall-less, wide and unpacked designs are left out with the reason", "[unit]") {
  WallFitPoint unpacked = point(5, 1.1, 0.0);
  unpacked.not_packed = "plates.count: too many";
  WallFitPoint ordered = point(4, 1.5, 0.30, true);
  ordered.crystal_fraction = 0.42;
  const WallFitSelection s = select_wall_fit_points(
      {point(0, 13.0, 0.40), point(1, 4.2, 0.42), point(2, 2.5, 0.45), point(3, 8.5, 0.41), ordered, unpacked,
       point(6, 1.9, 0.47, std::nullopt)});
  REQUIRE(s.used.size() == 3);
  CHECK(s.used[0].design == "i1_p0");
  CHECK(s.used[1].design == "i2_p0");
  CHECK(s.used[2].design == "i6_p0");  // order not analysed: kept
  REQUIRE(s.left_out.size() == 4);
  CHECK(s.left_out[0].reason.find("no inserts") != std::string::npos);
  CHECK(s.left_out[1].reason.find("D'/d = 8.5 above 8") != std::string::npos);
  CHECK(s.left_out[2].point.design == "i4_p0");
  CHECK(s.left_out[2].reason.find("ordered") == 0);
  CHECK(s.left_out[2].reason.find("0.42") != std::string::npos);
  CHECK(s.left_out[3].reason == "not packed: plates.count: too many");
  // D'/d = 8 itself is in.
  CHECK(select_wall_fit_points({point(1, 8.0, 0.4)}).used.size() == 1);
}

TEST_CASE("wall fit: too few points or too few distinct D'/d is no fit, with the reason", "[unit]") {
  WallFitSelection s;
  for (double N : {2.0, 3.0, 4.0}) s.used.push_back(point(1, N, wall_correlation(kTrue, N)));
  WallFit fit = fit_wall_correlation(s);
  CHECK_FALSE(fit.ok);
  CHECK(fit.error.find("3 usable designs") == 0);
  CHECK(fit.error.find("at least 4") != std::string::npos);
  s.used = {point(1, 2, 0.5), point(2, 2, 0.51), point(3, 3, 0.45), point(4, 3, 0.46)};
  fit = fit_wall_correlation(s);
  CHECK_FALSE(fit.ok);
  CHECK(fit.error.find("fewer than 3 distinct") != std::string::npos);
}

TEST_CASE("design D'/d: free-area weighted over the accessible cells", "[unit]") {
  // Cells 1 and 3 m^2 at D'/d 2 and 6 -> (2 + 18) / 4 = 5; the inaccessible one does not count.
  CHECK(design_gap_over_d({{1.0, 2.0, true}, {3.0, 6.0, true}, {5.0, 0.1, false}}, 20.0) == Approx(5.0));
  CHECK(design_gap_over_d({{5.0, 0.1, false}}, 20.0) == 20.0);  // nothing accessible: D/d
}
