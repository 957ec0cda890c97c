#include "app/pack_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <thread>

#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/packing_io.hpp"
#include "core/scene_echo.hpp"
#include "core/size_distribution.hpp"
#include "core/wall_clock.hpp"
#include "geometry/scene_plan.hpp"
#include "packers/dem/dem_packer.hpp"
#include "packers/drop/drop_packer.hpp"
#include "packers/rigid/rigid_packer.hpp"
#include "report/analysis_report.hpp"
#include "report/slice_svg.hpp"

namespace packbed {
namespace {

nlohmann::json drop_json(const DropStats& s) {
  return {{"placed", s.placed},
          {"redrops", s.redrops},
          {"abandoned", s.abandoned},
          {"events", s.events},
          {"events_per_sphere", s.placed > 0 ? double(s.events) / double(s.placed) : 0.0},
          {"max_events_one_sphere", s.max_events_one_sphere},
          {"reached_fill_height", s.reached_fill_height}};
}

nlohmann::json dem_json(const DemStats& s) {
  return {{"steps", s.steps},
          {"physical_time_s", s.physical_time_s},
          {"dt_s", s.dt_s},
          {"rayleigh_time_s", s.rayleigh_time_s},
          {"max_overlap_rel", s.max_overlap_rel},
          {"settled", s.settled},
          {"settled_by", s.settled_by},
          {"inserted", s.inserted},
          {"requested", s.requested},
          {"final_kinetic_energy_j", s.final_kinetic_energy},
          {"checkpoints_written", s.checkpoints_written},
          {"checkpoint_s", s.checkpoint_s},
          {"resumes", s.resumes},
          {"pack_s_all_segments", s.pack_s},
          {"mean_awake_fraction", s.mean_awake_fraction},
          {"sleeps", s.sleeps},
          {"wakes", s.wakes},
          {"asleep_at_end", s.asleep_at_end},
          {"shortcuts", s.shortcuts},
          {"warnings", s.warnings}};
}

nlohmann::json rigid_json(const RigidStats& s) {
  return {{"steps", s.steps},
          {"dt_s", s.dt_s},
          {"longest_dt_s", s.longest_dt_s},
          {"physical_time_s", s.physical_time_s},
          {"mean_sweeps_per_step", s.mean_sweeps_per_step},
          {"unconverged_steps", s.unconverged_steps},
          {"largest_sweep_limit", s.largest_sweep_limit},
          {"mean_awake_fraction", s.mean_awake_fraction},
          {"mean_contacts_per_step", s.mean_contacts_per_step},
          {"sleeps", s.sleeps},
          {"wakes", s.wakes},
          {"asleep_at_end", s.asleep_at_end},
          {"max_overlap_rel_run", s.max_overlap_rel_run},
          {"final_max_overlap_rel", s.final_max_overlap_rel},
          {"final_kinetic_energy_j", s.final_kinetic_energy},
          {"settled", s.settled},
          {"inserted", s.inserted},
          {"requested", s.requested},
          {"threads_used", s.threads_used},
          {"neighbour_list_builds", s.neighbour_list_builds},
          {"final_projection_sweeps", s.final_projection_sweeps},
          {"list_walk_fraction", s.list_walk_fraction},
          {"mean_solves_per_contact", s.mean_solves_per_contact},
          {"sleep_speed_m_s", s.sleep_speed},
          {"sleep_time_s", s.sleep_time},
          {"wake_speed_m_s", s.wake_speed},
          {"bounce_threshold_m_s", s.bounce_threshold},
          {"warnings", s.warnings}};
}

// What fell short in a pour that inserts spheres and waits for them to settle (dem, rigid).
std::string pour_shortfall(const std::string& method, std::int64_t inserted, std::int64_t requested, bool settled,
                           double max_time) {
  const std::string time_key = method + ".max_time";
  std::string shortfall;
  if (inserted < requested)
    shortfall = method + " inserted " + std::to_string(inserted) + " of " + std::to_string(requested) +
                " spheres (the insertion slab had no room for the rest)";
  if (!settled)
    shortfall += std::string(shortfall.empty() ? "" : "; ") + "the " + method + " bed did not settle within " + time_key + " = " +
                 std::to_string(max_time) + " s";
  return shortfall;
}

MethodOutput run_drop(const Scene& scene, const std::vector<double>& radii, int, const Progress& progress,
                      const RunControl&) {
  DropResult r = drop_pack(scene, radii, progress);
  std::string shortfall;
  const auto requested = static_cast<std::int64_t>(radii.size());
  if (r.stats.placed < requested && !r.stats.reached_fill_height)
    shortfall = "drop placed " + std::to_string(r.stats.placed) + " of " + std::to_string(requested) + " spheres (" +
                std::to_string(r.stats.abandoned) + " found no rest within drop.max_redrops)";
  return {std::move(r.packing), drop_json(r.stats), shortfall};
}

MethodOutput run_dem(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress,
                     const RunControl& control) {
  DemResult r = dem_pack(scene, radii, threads, progress, control.checkpoints);
  nlohmann::json report = dem_json(r.stats);
  report["per_particle_step_s"] = r.stats.per_particle_step_s;
  return {std::move(r.packing), report,
          pour_shortfall("dem", r.stats.inserted, r.stats.requested, r.stats.settled, scene.dem.max_time)};
}

MethodOutput run_rigid(const Scene& scene, const std::vector<double>& radii, int threads, const Progress& progress,
                       const RunControl&) {
  RigidResult r = rigid_pack(scene, radii, threads, progress);
  return {std::move(r.packing), rigid_json(r.stats),
          pour_shortfall("rigid", r.stats.inserted, r.stats.requested, r.stats.settled, scene.rigid.max_time)};
}

}  // namespace

const std::vector<PackingMethod>& packing_methods() {
  // One line per method; the first is the default.
  static const std::vector<PackingMethod> methods{
      {"drop", "fast, the default", run_drop},
      {"dem", "reference", run_dem, /*models_friction=*/true, /*checkpoints=*/true, /*reference=*/true},
      {"rigid", "rigid-sphere pour, dem's porosity in a fraction of its time; the sweep default", run_rigid,
       /*models_friction=*/true},
  };
  return methods;
}

const PackingMethod* find_packing_method(const std::string& name) {
  for (const PackingMethod& m : packing_methods())
    if (m.name == name) return &m;
  return nullptr;
}

const PackingMethod& packing_method(const std::string& name, const std::string& key) {
  if (const PackingMethod* m = find_packing_method(name)) return *m;
  throw InputError(key, "unknown method '" + name + "' (valid: " + joined(packing_method_names()) + ")");
}

std::vector<std::string> packing_method_names() {
  std::vector<std::string> names;
  for (const PackingMethod& m : packing_methods()) names.push_back(m.name);
  return names;
}

std::string packing_methods_help() {
  std::string help;
  for (const PackingMethod& m : packing_methods()) help += (help.empty() ? "" : ", ") + m.name + " (" + m.help + ")";
  return help;
}

const std::vector<std::string>& compare_methods() {
  static const std::vector<std::string> methods = [] {
    std::vector<std::string> names = packing_method_names();
    names.push_back("liggghts");
    return names;
  }();
  return methods;
}

PackRun pack_and_analyse(const Scene& scene, const std::string& method, int threads,
                         const Progress& progress, const AnalysisOptions& analysis, const RunControl& control) {
  const PackingMethod* packer = &packing_method(method);
  PackRun run;
  run.scene = scene;
  run.method = method;
  run.threads = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<double> radii = draw_radii(scene);
  const auto start = std::chrono::steady_clock::now();
  MethodOutput output = packer->pack(scene, radii, run.threads, progress, control);
  run.packing = std::move(output.packing);
  run.method_report = std::move(output.report);
  run.pour_error = std::move(output.shortfall);
  run.pack_s = seconds_since(start);
  // From here on the packing is kept whatever happens: an analysis that fails is reported with it.
  const auto analyse_start = std::chrono::steady_clock::now();
  try {
    run.analysis = analyse(run.packing, scene, analysis);
  } catch (const InputError& e) {
    run.analysis_error = e.what();
  }
  run.analyse_s = seconds_since(analyse_start);
  return run;
}

std::vector<std::string> notes_for_method(const std::vector<Note>& notes, const std::string& method) {
  std::vector<std::string> kept;
  for (const Note& note : notes)
    if (note.methods.empty() || method == "input" ||
        std::find(note.methods.begin(), note.methods.end(), method) != note.methods.end())
      kept.push_back(note.text);
  return kept;
}

void print_analysis_warnings(const AnalysisReport& analysis) {
  for (const std::string& w : analysis.warnings) std::cerr << "packbed: warning: " << w << "\n";
}

void print_scene_notes(const Scene& scene, const std::string& method) {
  for (const std::string& a : notes_for_method(scene.assumptions, method)) std::cerr << "packbed: assumed: " << a << "\n";
  for (const std::string& w : notes_for_method(scene.warnings, method)) std::cerr << "packbed: warning: " << w << "\n";
}

nlohmann::json report_json(const PackRun& run) {
  nlohmann::json report = run.analysis_error.empty() ? to_json(run.analysis) : nlohmann::json::object();
  if (!run.analysis_error.empty()) report["analysis_failed"] = run.analysis_error;
  if (!run.ensemble.is_null()) report["porosity"]["ensemble"] = run.ensemble;
  if (!run.pour_error.empty()) report["pour_incomplete"] = run.pour_error;
  report["packbed_version"] = PACKBED_VERSION;
  report["method"] = run.method;
  report["particles"] = run.packing.size();
  report["seed"] = run.scene.seed;
  report["threads"] = run.threads;
  report["timing"] = {{"pack_s", run.pack_s}, {"analyse_s", run.analyse_s}};
  if (run.method_report.contains("per_particle_step_s"))
    report["timing"]["per_particle_step_s"] = run.method_report["per_particle_step_s"];
  if (!run.method_report.is_null()) report[run.method] = run.method_report;
  report["scene"] = to_json(run.scene);
  report["plan"] = plan_json(run.scene);
  report["assumptions"] = notes_for_method(run.scene.assumptions, run.method);
  std::vector<std::string> warnings = notes_for_method(run.scene.warnings, run.method);
  warnings.insert(warnings.end(), run.analysis.warnings.begin(), run.analysis.warnings.end());
  report["warnings"] = warnings;
  return report;
}

nlohmann::json plan_json(const Scene& scene) {
  const ScenePlan plan = plan_scene(scene);
  nlohmann::json cells = nlohmann::json::array();
  for (const CellPlan& c : plan.cells) {
    std::vector<double> diameters;
    for (std::size_t k : c.classes) diameters.push_back(scene.sizes.classes[k].diameter);
    cells.push_back({{"name", c.cell.name}, {"free_area_m2", c.cell.area}, {"max_diameter_m", 2 * c.cell.max_radius},
                     {"admitted_diameters_m", diameters}});
  }
  return {{"outer_face_radius_m", plan.outer_face},
          {"free_area_m2", plan.free_area},
          {"expected_bed_height_m", plan.expected_bed_height},
          {"expected_packing_fraction", kExpectedPackingFraction},
          {"cells", cells}};
}

void print_plan(std::ostream& out, const Scene& scene) {
  const ScenePlan plan = plan_scene(scene);
  const bool at_fill_height = scene.amount.fill_height && *scene.amount.fill_height == plan.expected_bed_height;
  char how[64], line[240];
  if (at_fill_height) std::snprintf(how, sizeof how, "(the fill height)");
  else std::snprintf(how, sizeof how, "at packing fraction %g", kExpectedPackingFraction);
  std::snprintf(line, sizeof line, "packbed: plan: expected bed height %.4g mm %s over a free area of %.6g mm^2 in %zu cell%s\n",
                plan.expected_bed_height * 1e3, how, plan.free_area * 1e6, plan.cells.size(), plan.cells.size() == 1 ? "" : "s");
  out << line;
}

void print_summary(std::ostream& out, const PackRun& run) {
  out << std::fixed << std::setprecision(3);
  if (run.method == "input")
    out << run.packing.size() << " spheres read\n";
  else
    out << "method " << run.method << ", " << run.packing.size() << " spheres packed in "
        << run.pack_s << " s\n";
  if (!run.analysis_error.empty()) {
    out << "not analysed (see the error)\n";
    return;
  }
  const nlohmann::json porosity = to_json(run.analysis)["porosity"];
  out << "bulk porosity " << std::setprecision(4) << porosity["bulk"]["mean"].get<double>()
      << " ± " << porosity["bulk"]["std"].get<double>() << " over "
      << porosity["windows"].size() << " windows (analysis " << std::setprecision(3)
      << run.analyse_s << " s)\n";
  if (run.ensemble.is_null()) return;
  const nlohmann::json& e = run.ensemble;
  out << "over " << e["k"].get<int>() << " seeds: bulk porosity " << std::setprecision(4) << e["mean"].get<double>()
      << " ± " << e["std"].get<double>() << " (standard error " << e["stderr"].get<double>() << ")\n";
}

void write_analysis_files(OutputDir& out, const PackRun& run, const std::string& prefix) {
  out.file(prefix + "report.json") << report_json(run).dump(2) << '\n';
  if (!run.analysis_error.empty()) return;
  write_profile_csv(out.file(prefix + "profile.csv"), run.analysis);
  write_rdf_csv(out.file(prefix + "rdf.csv"), run.analysis);
  out.file(prefix + "profile.svg") << profile_svg(run.analysis);
  out.file(prefix + "rdf.svg") << rdf_svg(run.analysis);
  out.file(prefix + "slice.svg") << slice_svg(slice_figure(run.packing, run.scene, porosity::mid_bed(run.analysis),
                                                           porosity::default_section_angle(run.scene), "mid-bed"));
}

void write_run_files(OutputDir& out, const std::string& prefix, const PackRun& run) {
  write_particles_csv(out.file(prefix + "particles.csv"), run.packing);
  const double R = run.scene.container.diameter / 2;
  write_lammps_dump(out.file(prefix + "particles.dump"), run.packing, Vec3(-R, -R, 0),
                    Vec3(R, R, run.scene.container.height));
  write_vtk(out.file(prefix + "particles.vtk"), run.packing);
  write_analysis_files(out, run, prefix);
}

int report_run_errors(const PackRun& run) {
  if (!run.pour_error.empty()) std::cerr << "packbed: error: " << pour_incomplete_text(run.pour_error) << "\n";
  if (!run.analysis_error.empty()) std::cerr << "packbed: error: analysis failed after packing: " << run.analysis_error << "\n";
  if (!run.analysis_error.empty()) return kExitAnalysisFailed;
  if (!run.pour_error.empty()) return kExitPourIncomplete;
  return 0;
}

int report_run_errors(const std::vector<PackRun>& runs) {
  int code = 0;
  for (const PackRun& run : runs) {
    const int c = report_run_errors(run);
    if (c == kExitAnalysisFailed || (c != 0 && code == 0)) code = c;
  }
  return code;
}

}  // namespace packbed
