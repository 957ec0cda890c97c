// `packbed calibrate`: the paper's calibration — pours of one scene (dem, as the paper, or rigid),
// varying one parameter until the bulk porosity hits a target.
// Parse -> load scene -> root search (app/calibration.hpp) -> print.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/calibration.hpp"
#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/scene_echo.hpp"

namespace packbed {
namespace {

struct CalibrateOptions {
  SceneOptions scene;
  double target = 0.0, tolerance = 0.002;
  std::string param, bracket = "0.05,0.6", out, method = "dem";
  int max_runs = 8, threads = 0;
};

std::vector<std::string> friction_methods() {
  std::vector<std::string> names;
  for (const PackingMethod& m : packing_methods())
    if (m.models_friction) names.push_back(m.name);
  return names;
}

std::pair<double, double> parse_bracket(const std::string& text) {
  const std::size_t comma = text.find(',');
  double lo = 0, hi = 0;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t used = 0;
    lo = std::stod(text.substr(0, comma), &used);
    if (used != comma) throw std::invalid_argument("trailing text");
    const std::string rest = text.substr(comma + 1);
    hi = std::stod(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("--bracket", "'" + text + "' is not lo,hi (e.g. 0.05,0.6)");
  }
  if (!(lo >= 0) || !(hi > lo)) throw InputError("--bracket", "needs 0 <= lo < hi (got '" + text + "')");
  return {lo, hi};
}

void run_calibrate(const CalibrateOptions& o) {
  if (o.param != "friction")
    throw InputError("--param", "unknown parameter '" + o.param + "' (valid: friction, the particle-particle friction)");
  if (o.scene.friction)
    throw InputError("--friction", "calibrate varies the particle-particle friction itself; give its range with --bracket");
  if (!(o.target > 0 && o.target < 1)) throw InputError("--target-porosity", "must lie in (0, 1)");
  if (!(o.tolerance > 0)) throw InputError("--tolerance", "must be positive");
  if (o.max_runs < 2) throw InputError("--max-runs", "must be at least 2 (the two bracket ends)");
  if (!packing_method(o.method).models_friction)
    throw InputError("--method", o.method + " does not model friction (its bed is the same at any friction); use one of: " +
                                     joined(friction_methods()));
  const auto [lo, hi] = parse_bracket(o.bracket);
  const Scene base = load_scene(o.scene);
  if (!o.out.empty()) check_output_dir(o.out, "calibrate");
  print_scene_notes(base, o.method);

  CalibrationSearch search;
  search.target = o.target;
  search.lo = lo;
  search.hi = hi;
  search.tolerance = o.tolerance;
  search.max_evaluations = o.max_runs;
  search.parameter_name = "particle-particle friction";
  std::printf("calibrating particle-particle friction of scene %s (seed %llu) to porosity %.4f ± %.4f by %s\n",
              base.name.c_str(), static_cast<unsigned long long>(base.seed), o.target, o.tolerance, o.method.c_str());
  std::printf("%4s  %10s  %10s  %10s  %8s\n", "run", "friction", "porosity", "std", "pack [s]");
  std::fflush(stdout);
  // What each pour gave beside its porosity, in the order of the search's steps.
  struct Pour {
    double porosity_std, pack_s;
    std::string incomplete;  // why the pour did not finish, or empty
  };
  std::vector<Pour> pours;
  auto response = [&](double friction) {
    Scene scene = base;
    scene.particle_particle.friction = friction;
    char label[64];
    std::snprintf(label, sizeof label, "%s mu=%.4g", o.method.c_str(), friction);
    const PackRun run = pack_and_analyse(scene, o.method, o.threads, make_progress_bar(label), table_analysis());
    if (!run.analysis_error.empty())  // no porosity to calibrate on: stop rather than use a made-up one
      throw RunFailure(o.method + " run at friction " + std::to_string(friction) + ": " + run.analysis_error,
                       kExitAnalysisFailed);
    // A pour that did not settle (or insert every sphere) still has a porosity, and it is used; but
    // the user is told, here and in calibrate.json, rather than given a fit that hides it.
    if (!run.pour_error.empty())
      std::fprintf(stderr, "packbed: warning: %s run at friction %g: %s\n", o.method.c_str(), friction,
                   pour_incomplete_text(run.pour_error).c_str());
    pours.push_back({run.analysis.bulk_std, run.pack_s, run.pour_error});
    return run.analysis.bulk_mean;
  };
  auto on_step = [&](const CalibrationStep& s) {
    std::printf("%4zu  %10.5f  %10.5f  %10.5f  %8.2f\n", pours.size(), s.value, s.response, pours.back().porosity_std,
                pours.back().pack_s);
    std::fflush(stdout);
  };
  const CalibrationResult result = calibrate(response, search, on_step);
  if (result.converged)
    std::printf("calibrated friction %.5f -> porosity %.5f (target %.4f ± %.4f) after %zu runs\n", result.value,
                result.response, o.target, o.tolerance, result.steps.size());
  else
    std::printf("not converged after %zu runs: closest friction %.5f -> porosity %.5f (target %.4f ± %.4f)\n",
                result.steps.size(), result.value, result.response, o.target, o.tolerance);
  const auto unfinished = std::count_if(pours.begin(), pours.end(), [](const Pour& p) { return !p.incomplete.empty(); });
  if (unfinished > 0)
    std::printf("%td of the %zu pours did not finish (see the warnings); their porosities were used as they are\n",
                unfinished, pours.size());
  if (!o.out.empty()) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t k = 0; k < result.steps.size(); ++k) {
      steps.push_back({{"friction", result.steps[k].value}, {"porosity", result.steps[k].response},
                       {"porosity_std", pours[k].porosity_std}, {"pack_s", pours[k].pack_s}});
      if (!pours[k].incomplete.empty()) steps.back()["pour_incomplete"] = pours[k].incomplete;
    }
    OutputDir out(o.out, "calibrate");
    out.file("calibrate.json") << nlohmann::json{{"parameter", "particle_particle.friction"},
                                                 {"method", o.method},
                                                 {"target_porosity", o.target},
                                                 {"tolerance", o.tolerance},
                                                 {"bracket", {lo, hi}},
                                                 {"converged", result.converged},
                                                 {"friction", result.value},
                                                 {"porosity", result.response},
                                                 {"runs", steps},
                                                 {"scene", to_json(base)}}
                                      .dump(2)
                               << '\n';
    out.commit();
  }
  if (!result.converged)
    throw std::runtime_error("calibration did not reach the tolerance within --max-runs " + std::to_string(o.max_runs));
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cal = app.add_subcommand(
      "calibrate", "find the particle-particle friction at which a pour (" + joined(friction_methods(), " or ") +
                      ") gives a target bulk porosity");
  add_scene_options(*cal, o->scene);
  cal->add_option("--target-porosity", o->target, "bulk porosity to reach")->required();
  cal->add_option("--param", o->param, "parameter to vary: friction (particle-particle)")->required();
  cal->add_option("--tolerance", o->tolerance, "accept |porosity - target| <= this (default 0.002)");
  cal->add_option("--method", o->method,
                  "the packer whose pours are calibrated: " + joined(friction_methods(), " or ") + " (default " + o->method +
                      ", as the paper)")
      ->check(CLI::IsMember(packing_method_names()));
  cal->add_option("--max-runs", o->max_runs, "pours at most, bracket ends included (default 8)");
  cal->add_option("--bracket", o->bracket, "friction range lo,hi searched (default 0.05,0.6)");
  add_threads_option(*cal, o->threads, "threads per pour (0 = all cores)");
  cal->add_option("--out", o->out, "also write calibrate.json (the runs and the result) here");
  cal->callback([o] { run_calibrate(*o); });
}

}  // namespace packbed
