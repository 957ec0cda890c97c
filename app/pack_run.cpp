#include "app/pack_run.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

#include "core/input_error.hpp"
#include "core/joined.hpp"
#include "core/output_dir.hpp"
#include "core/packing_io.hpp"
#include "core/scene_echo.hpp"
#include "core/size_distribution.hpp"
#include "packers/dem/dem_packer.hpp"
#include "packers/drop/drop_packer.hpp"
#include "packers/rigid/rigid_packer.hpp"
#include "report/analysis_report.hpp"

namespace packbed {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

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
          {"inserted", s.inserted},
          {"requested", s.requested},
          {"threads_used", s.threads_used},
          {"final_kinetic_energy_j", s.final_kinetic_energy},
          {"warnings", s.warnings}};
}

nlohmann::json rigid_json(const RigidStats& s) {
  return {{"steps", s.steps},
          {"dt_s", s.dt_s},
          {"physical_time_s", s.physical_time_s},
          {"mean_sweeps_per_step", s.mean_sweeps_per_step},
          {"unconverged_steps", s.unconverged_steps},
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
          {"threads_used", 1},
          {"sleep_speed_m_s", s.sleep_speed},
          {"sleep_time_s", s.sleep_time},
          {"wake_speed_m_s", s.wake_speed},
          {"bounce_threshold_m_s", s.bounce_threshold},
          {"warnings", s.warnings}};
}

}  // namespace

const std::vector<std::string>& packing_methods() {
  static const std::vector<std::string> methods{"drop", "dem", "rigid"};
  return methods;
}

const std::vector<std::string>& compare_methods() {
  static const std::vector<std::string> methods{"drop", "dem", "rigid", "liggghts"};
  return methods;
}

PackRun pack_and_analyse(const Scene& scene, const std::string& method, int threads,
                         const Progress& progress, const AnalysisOptions& analysis) {
  PackRun run;
  run.scene = scene;
  run.method = method;
  run.threads = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<double> radii = draw_radii(scene);
  const auto start = std::chrono::steady_clock::now();
  if (method == "drop") {
    DropResult result = drop_pack(scene, radii, progress);
    run.packing = std::move(result.packing);
    run.method_report = drop_json(result.stats);
  } else if (method == "dem") {
    DemResult result = dem_pack(scene, radii, run.threads, progress);
    run.packing = std::move(result.packing);
    run.method_report = dem_json(result.stats);
    run.method_report["per_particle_step_s"] = result.stats.per_particle_step_s;
  } else if (method == "rigid") {
    RigidResult result = rigid_pack(scene, radii, run.threads, progress);
    run.packing = std::move(result.packing);
    run.method_report = rigid_json(result.stats);
  } else {
    throw InputError("--method", "unknown method '" + method + "' (valid: " + joined(packing_methods()) + ")");
  }
  run.pack_s = seconds_since(start);
  const auto analyse_start = std::chrono::steady_clock::now();
  run.analysis = analyse(run.packing, scene, analysis);
  run.analyse_s = seconds_since(analyse_start);
  return run;
}

std::vector<std::string> notes_for_method(const std::vector<std::string>& notes, const std::string& method) {
  if (method != "drop") return notes;
  std::vector<std::string> kept;
  for (const std::string& note : notes)
    if (note.rfind("dem", 0) != 0) kept.push_back(note);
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
  nlohmann::json report = to_json(run.analysis);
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
  report["assumptions"] = notes_for_method(run.scene.assumptions, run.method);
  std::vector<std::string> warnings = notes_for_method(run.scene.warnings, run.method);
  warnings.insert(warnings.end(), run.analysis.warnings.begin(), run.analysis.warnings.end());
  report["warnings"] = warnings;
  return report;
}

void print_summary(std::ostream& out, const PackRun& run) {
  const nlohmann::json porosity = to_json(run.analysis)["porosity"];
  out << std::fixed << std::setprecision(3);
  if (run.method == "input")
    out << run.packing.size() << " spheres read\n";
  else
    out << "method " << run.method << ", " << run.packing.size() << " spheres packed in "
        << run.pack_s << " s\n";
  out << "bulk porosity " << std::setprecision(4) << porosity["bulk"]["mean"].get<double>()
      << " ± " << porosity["bulk"]["std"].get<double>() << " over "
      << porosity["windows"].size() << " windows (analysis " << std::setprecision(3)
      << run.analyse_s << " s)\n";
}

void write_analysis_files(OutputDir& out, const PackRun& run) {
  out.file("report.json") << report_json(run).dump(2) << '\n';
  write_profile_csv(out.file("profile.csv"), run.analysis);
  write_rdf_csv(out.file("rdf.csv"), run.analysis);
  out.file("profile.svg") << profile_svg(run.analysis);
  out.file("rdf.svg") << rdf_svg(run.analysis);
}

void write_run(const std::string& dir, const PackRun& run) {
  OutputDir out(dir);
  write_particles_csv(out.file("particles.csv"), run.packing);
  const double R = run.scene.container.diameter / 2;
  write_lammps_dump(out.file("particles.dump"), run.packing, Vec3(-R, -R, 0),
                    Vec3(R, R, run.scene.container.height));
  write_vtk(out.file("particles.vtk"), run.packing);
  write_analysis_files(out, run);
  out.commit();
}

}  // namespace packbed
