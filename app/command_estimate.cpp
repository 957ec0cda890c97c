// `packbed estimate --fit FILE [scene options] [--json]`: the porosity of one design from the wall
// correlation a sweep fitted (`sweep --fit`, sweep.json "fit"), in milliseconds: the scene is resolved,
// its D'/d taken from the scene plan (porosity/cell_gap.hpp, the owner the sweep's records use too)
// and the fitted curve evaluated there. Nothing is packed.
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "core/input_error.hpp"
#include "porosity/cell_gap.hpp"
#include "report/table_format.hpp"
#include "report/wall_fit_report.hpp"

namespace packbed {
namespace {

struct EstimateOptions {
  SceneOptions scene;
  std::string fit_file;
  bool json = false;
};

nlohmann::json read_sweep_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--fit", "cannot read '" + path + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw InputError("--fit", "'" + path + "' is not JSON (give the sweep.json of a sweep run with --fit)");
  }
}

// Why the design lies beyond what was fitted; empty when it lies within.
std::vector<std::string> extrapolation_reasons(const porosity::WallFit& fit, const Scene& scene, double N) {
  std::vector<std::string> reasons;
  if (N < fit.gap_over_d_min || N > fit.gap_over_d_max)
    reasons.push_back("D'/d = " + fmt("%.3f", N) + " lies outside the fitted D'/d range " +
                      fmt("%.3f", fit.gap_over_d_min) + " .. " + fmt("%.3f", fit.gap_over_d_max));
  if (scene.inserts.count == 0) reasons.push_back("the design has no inserts; the fit is of systems with inserts");
  return reasons;
}

void run_estimate(const EstimateOptions& o) {
  const nlohmann::json sweep = read_sweep_json(o.fit_file);
  const nlohmann::json fit_json = sweep.is_object() && sweep.contains("fit") ? sweep.at("fit") : nlohmann::json();
  const porosity::WallFit fit = wall_fit_from_json(fit_json, "--fit " + o.fit_file);
  const std::string method = fit_json.value("method", std::string("?"));
  const Scene scene = load_scene(o.scene);
  const double N = porosity::planned_gap_over_d(scene);
  const double porosity = porosity::wall_correlation(fit.value, N);
  const double error = porosity::wall_correlation_standard_error(fit, N);
  const std::vector<std::string> outside = extrapolation_reasons(fit, scene, N);
  for (const std::string& w : outside) std::cerr << "packbed: warning: " << w << ": the porosity is extrapolated\n";
  if (o.json) {
    std::cout << nlohmann::json{{"dprime_over_d", N},
                                {"porosity", porosity},
                                {"standard_error", error},
                                {"extrapolated", !outside.empty()},
                                {"warnings", outside},
                                {"fit",
                                 {{"file", o.fit_file},
                                  {"method", method},
                                  {"eps_inf", fit.value.eps_inf},
                                  {"A", fit.value.A},
                                  {"B", fit.value.B},
                                  {"r_squared", fit.r_squared ? nlohmann::json(*fit.r_squared) : nlohmann::json(nullptr)},
                                  {"dprime_over_d_range", {fit.gap_over_d_min, fit.gap_over_d_max}}}}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << "porosity " << fmt("%.4f", porosity) << " ± " << fmt("%.4f", error) << " (fitted curve) at D'/d = "
            << fmt("%.3f", N) << (outside.empty() ? "" : ", extrapolated") << "\n"
            << wall_fit_line(fit, method) << "; fitted D'/d " << fmt("%.3f", fit.gap_over_d_min) << " .. "
            << fmt("%.3f", fit.gap_over_d_max) << "\n";
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto o = std::make_shared<EstimateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "estimate", "porosity of a design from a sweep's wall correlation fit (sweep --fit), without packing");
  cmd->add_option("--fit", o->fit_file, "sweep.json of a sweep run with --fit")->required();
  add_scene_options(*cmd, o->scene);
  cmd->add_flag("--json", o->json, "print JSON (dprime_over_d, porosity, standard_error, extrapolated, fit)");
  cmd->callback([o] { run_estimate(*o); });
}

}  // namespace packbed
