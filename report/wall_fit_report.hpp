#pragma once
// The wall correlation fit (porosity/wall_correlation_fit.hpp) as the sweep writes it: the `fit` object
// of sweep.json (read back by `packbed estimate --fit`), a Markdown section and the curve to plot.
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "porosity/wall_correlation_fit.hpp"
#include "report/svg_plot.hpp"

namespace packbed {

// status "ok" or "failed" (with error); eps_inf, A, B, standard_errors, covariance (3x3, order eps_inf,
// A, B), r_squared, residual_std, dprime_over_d_range, points_used, left_out (each with its reason).
nlohmann::json to_json(const porosity::WallFit& fit);

// The fit read back from that object. Throws InputError on `key` when it is not one, or not an ok fit.
porosity::WallFit wall_fit_from_json(const nlohmann::json& j, const std::string& key);

// "## Wall correlation fit" with the parameters, R^2, the points used and left out. `method`: whose
// porosities were fitted.
void write_wall_fit_markdown(std::ostream& out, const porosity::WallFit& fit, const std::string& method);

// One line: "wall fit (drop, 6 designs): eps = 0.3712 + 0.412 exp(-0.58 D'/d), R^2 0.973".
std::string wall_fit_line(const porosity::WallFit& fit, const std::string& method);

// The fitted curve over the range of the points used (101 samples).
PlotSeries wall_fit_series(const porosity::WallFit& fit);

}  // namespace packbed
