#include "report/wall_fit_report.hpp"

#include "core/input_error.hpp"
#include "report/table_format.hpp"

namespace packbed {
namespace {

using porosity::WallFit;
using porosity::WallFitPoint;

nlohmann::json point_json(const WallFitPoint& p) {
  return {{"design", p.design},
          {"inserts", p.inserts},
          {"dprime_over_d", p.gap_over_d},
          {"porosity", p.not_packed.empty() ? nlohmann::json(p.porosity) : nlohmann::json(nullptr)},
          {"ordered", p.ordered ? nlohmann::json(*p.ordered) : nlohmann::json(nullptr)}};
}

nlohmann::json parameters_json(const porosity::WallFitParameters& p) {
  return {{"eps_inf", p.eps_inf}, {"A", p.A}, {"B", p.B}};
}

std::string equation(const WallFit& f) {
  return "eps = " + fmt("%.4f", f.value.eps_inf) + " + " + fmt("%.4g", f.value.A) + " exp(-" + fmt("%.4g", f.value.B) +
         " D'/d)";
}

}  // namespace

nlohmann::json to_json(const WallFit& f) {
  nlohmann::json used = nlohmann::json::array(), left = nlohmann::json::array();
  for (const WallFitPoint& p : f.points.used) used.push_back(point_json(p));
  for (const porosity::LeftOutPoint& l : f.points.left_out) {
    nlohmann::json j = point_json(l.point);
    j["reason"] = l.reason;
    left.push_back(j);
  }
  nlohmann::json j = {{"status", f.ok ? "ok" : "failed"},
                      {"error", f.error},
                      {"model", "eps = eps_inf + A exp(-B N), N = D'/d (De Klerk's form)"},
                      {"selection", "designs with inserts, D'/d <= " + fmt("%g", porosity::kWallFitMaxGapOverD) +
                                        ", ordered beds (q6 bond order) left out"},
                      {"points_used", used},
                      {"left_out", left}};
  if (!f.ok) return j;
  j.update(parameters_json(f.value));
  j["standard_errors"] = parameters_json(f.standard_error);
  nlohmann::json cov = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) cov.push_back({f.covariance(r, 0), f.covariance(r, 1), f.covariance(r, 2)});
  j["covariance"] = cov;
  j["r_squared"] = f.r_squared ? nlohmann::json(*f.r_squared) : nlohmann::json(nullptr);
  j["residual_std"] = f.residual_std;
  j["iterations"] = f.iterations;
  j["dprime_over_d_range"] = {f.gap_over_d_min, f.gap_over_d_max};
  return j;
}

WallFit wall_fit_from_json(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object()) throw InputError(key, "holds no fit (no \"fit\" object: run the sweep with --fit)");
  if (j.value("status", "") != "ok")
    throw InputError(key, "its fit failed: " + j.value("error", std::string("no status")));
  WallFit f;
  try {
    f.value = {j.at("eps_inf").get<double>(), j.at("A").get<double>(), j.at("B").get<double>()};
    const nlohmann::json& se = j.at("standard_errors");
    f.standard_error = {se.at("eps_inf").get<double>(), se.at("A").get<double>(), se.at("B").get<double>()};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.covariance(r, c) = j.at("covariance").at(r).at(c).get<double>();
    if (!j.at("r_squared").is_null()) f.r_squared = j.at("r_squared").get<double>();
    f.residual_std = j.at("residual_std").get<double>();
    f.gap_over_d_min = j.at("dprime_over_d_range").at(0).get<double>();
    f.gap_over_d_max = j.at("dprime_over_d_range").at(1).get<double>();
    for (const nlohmann::json& p : j.at("points_used")) {
      WallFitPoint point;
      point.design = p.at("design").get<std::string>();
      point.inserts = p.at("inserts").get<int>();
      point.gap_over_d = p.at("dprime_over_d").get<double>();
      point.porosity = p.at("porosity").get<double>();
      f.points.used.push_back(point);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(key, std::string("its fit object is incomplete: ") + e.what());
  }
  f.ok = true;
  return f;
}

std::string wall_fit_line(const WallFit& f, const std::string& method) {
  if (!f.ok) return "wall fit (" + method + "): none: " + f.error;
  return "wall fit (" + method + ", " + std::to_string(f.points.used.size()) + " designs): " + equation(f) +
         ", R^2 " + (f.r_squared ? fmt("%.3f", *f.r_squared) : std::string("undefined"));
}

void write_wall_fit_markdown(std::ostream& out, const WallFit& f, const std::string& method) {
  out << "\n## Wall correlation fit\n\n";
  out << "De Klerk's form eps = eps_inf + A exp(-B N), N = D'/d, fitted by least squares to the " << method
      << " porosities of the designs with inserts and D'/d <= " << fmt("%g", porosity::kWallFitMaxGapOverD)
      << ", ordered beds left out.\n\n";
  if (!f.ok) {
    out << "No fit: " << f.error << ".\n";
  } else {
    TextTable t;
    t.header = {"parameter", "value", "standard error"};
    t.first_column_left = true;
    t.rows = {{"eps_inf", fmt("%.5f", f.value.eps_inf), fmt("%.2g", f.standard_error.eps_inf)},
              {"A", fmt("%.5f", f.value.A), fmt("%.2g", f.standard_error.A)},
              {"B", fmt("%.5f", f.value.B), fmt("%.2g", f.standard_error.B)}};
    write_markdown(out, t);
    out << "\n" << equation(f) << "; R² = " << (f.r_squared ? fmt("%.4f", *f.r_squared) : std::string("undefined"))
        << ", residual std " << fmt("%.2g", f.residual_std) << ", " << f.points.used.size() << " designs, D'/d "
        << fmt("%.2f", f.gap_over_d_min) << " .. " << fmt("%.2f", f.gap_over_d_max)
        << ". Standard errors from s² (JᵀJ)⁻¹ at the optimum.\n";
  }
  if (!f.points.left_out.empty()) {
    out << "\nLeft out:\n\n";
    for (const porosity::LeftOutPoint& l : f.points.left_out) out << "- " << l.point.design << ": " << l.reason << '\n';
  }
}

PlotSeries wall_fit_series(const WallFit& f) {
  PlotSeries s;
  s.label = "fit";
  if (!f.ok) return s;
  for (int i = 0; i <= 100; ++i) {
    const double x = f.gap_over_d_min + (f.gap_over_d_max - f.gap_over_d_min) * i / 100.0;
    s.x.push_back(x);
    s.y.push_back(porosity::wall_correlation(f.value, x));
  }
  return s;
}

}  // namespace packbed
