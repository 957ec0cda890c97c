// `packbed export liggghts|stl [scene options] --out DIR`:
// - liggghts: the same scene as a LIGGGHTS 3.8 input deck (in.packbed + STL meshes), for large beds
//   on a cluster; `packbed analyse DIR/packing.dump` reads the result back.
// - stl: the walls and a packed bed (packed on the spot, or read with --packing) as STL solids for a
//   particle-resolved CFD mesh, with a contact treatment and its porosity change (report/stl_export).
#include <filesystem>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "app/progress_bar.hpp"
#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/output_dir.hpp"
#include "core/packing_io.hpp"
#include "core/size_distribution.hpp"
#include "packers/dem/liggghts_deck.hpp"
#include "porosity/contact_treatment.hpp"
#include "report/stl_export.hpp"

namespace packbed {
namespace fs = std::filesystem;
namespace {

struct ExportOptions {
  SceneOptions scene;
  std::string format, out;
  // liggghts only
  std::string insertion;
  // stl only
  std::string packing, method = packing_methods().front().name;
  int threads = 0;
  StlOptions stl;
  porosity::ContactTreatment treatment;
};

// The options only `export stl` reads; given to `export liggghts` they are an error, not ignored.
const std::vector<std::string> kStlOnly = {"--packing", "--method", "--threads", "--ascii", "--sphere-subdivisions",
                                           "--segments", "--shrink", "--caps", "--bridges"};

// A number in [lo, hi): CLI11's Range includes its upper end.
CLI::Validator below(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        double x = 0.0;
        std::size_t used = 0;
        try {
          x = std::stod(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size() || !(x >= lo && x < hi))
          return "must be a number from " + number_text(lo) + " up to (not including) " + number_text(hi) +
                 " (got " + v + ")";
        return "";
      },
      "[" + number_text(lo) + ", " + number_text(hi) + ")");
}

void add_stl_options(CLI::App& cmd, ExportOptions& o) {
  const std::string group = "export stl";
  cmd.add_option("--packing", o.packing,
                 "stl: the bed from this file (CSV x,y,z,r, LIGGGHTS/LAMMPS dump, or x y z r) instead of packing it")
      ->group(group);
  cmd.add_option("--method", o.method, "stl: packer when there is no --packing: " + packing_methods_help())
      ->check(CLI::IsMember(packing_method_names()))->group(group);
  add_threads_option(cmd, o.threads, "stl: packer threads (0 = all cores)");
  cmd.get_option("--threads")->group(group);
  cmd.add_flag("--ascii", o.stl.ascii, "stl: ASCII STL ('solid NAME') instead of binary")->group(group);
  cmd.add_option("--sphere-subdivisions", o.stl.sphere_subdivisions,
                 "stl: icosphere level, 20 x 4^N triangles per sphere (default 3: 1280, 64 kB per sphere in binary, volume 0.86 % low; 2: 320, 3.4 % low)")
      ->check(CLI::Range(0, 6))->group(group);
  cmd.add_option("--segments", o.stl.segments, "stl: polygon sides of the cylindrical walls (default 128)")
      ->check(CLI::Range(8, 65536))->group(group);
  cmd.add_option("--shrink", o.treatment.shrink, "stl: shrink every radius by this fraction F (radius x (1 - F))")
      ->check(below(0, 1))->group(group);
  cmd.add_option("--caps", o.treatment.caps,
                 "stl: flatten every contact (particles and walls) closer than H x the smaller diameter to "
                 "that gap, cutting each sphere by a plane")
      ->check(below(0, 0.5))->group(group);
  cmd.add_option("--bridges", o.treatment.bridges,
                 "stl: a cylinder of diameter D x the smaller diameter at every particle contact, written as "
                 "separate closed bodies (solid 'bridges') overlapping the spheres")
      ->check(below(0, 1))->group(group);
}

void check_stl_options(const CLI::App& cmd, const ExportOptions& o) {
  if (cmd.count("--insertion")) throw InputError("--insertion", "only for `export liggghts`");
  const porosity::ContactTreatment& t = o.treatment;
  if (t.caps > 0 && t.shrink > 0) throw InputError("--caps", "cannot be combined with --shrink (choose one)");
  if (t.caps > 0 && t.bridges > 0) throw InputError("--caps", "cannot be combined with --bridges (choose one)");
  if (t.bridges > 0 && t.bridges >= 1 - t.shrink)
    throw InputError("--bridges", "must be below 1 - shrink = " + number_text(1 - t.shrink) +
                                      " (a bridge thinner than the shrunk spheres)");
  if (!o.packing.empty()) {
    if (cmd.count("--method")) throw InputError("--method", "not with --packing (the bed is read from the file)");
    std::error_code ec;
    if (!fs::is_regular_file(o.packing, ec)) throw InputError("--packing", "cannot read '" + o.packing + "'");
  }
}

// The bed and its analysis: read from --packing, or packed now (the run's errors end the command).
PackRun bed_for_stl(const Scene& scene, const ExportOptions& o) {
  if (o.packing.empty()) {
    PackRun run = pack_and_analyse(scene, o.method, o.threads, make_progress_bar(o.method), table_analysis());
    if (!run.pour_error.empty()) std::cerr << "packbed: warning: " << pour_incomplete_text(run.pour_error) << "\n";
    if (!run.analysis_error.empty())
      throw RunFailure("analysis failed after packing: " + run.analysis_error, kExitAnalysisFailed);
    return run;
  }
  PackRun run;
  run.scene = scene;
  run.method = "input";
  try {
    run.packing = read_packing(o.packing);
  } catch (const InputError& e) {
    throw InputError("--packing", e.what());
  }
  run.analysis = analyse(run.packing, scene, table_analysis());
  return run;
}

void print_stl_summary(const nlohmann::json& manifest, const std::string& out) {
  std::cout << "STL (" << manifest["format"].get<std::string>() << ") written to " << out << ":\n";
  for (const auto& s : manifest["solids"])
    std::cout << "  " << s["file"].get<std::string>() << "  " << s["triangles"].get<std::size_t>() << " triangles, "
              << s["kind"].get<std::string>() << "\n";
  const auto& p = manifest["porosity"];
  std::cout << "porosity over the bed span: " << number_text(p["bed"].get<double>(), 5) << "\n";
  for (const auto& e : manifest["treatment"])
    std::cout << "  " << e["name"].get<std::string>() << " " << number_text(e["parameter"].get<double>())
              << ": porosity change " << number_text(e["porosity_change"].get<double>(), 4) << " ("
              << e["applied"].get<std::int64_t>() << " applied)\n";
  if (!manifest["treatment"].empty())
    std::cout << "treated porosity: " << number_text(p["treated"].get<double>(), 5) << "\n";
}

void run_stl_export(const CLI::App& cmd, const ExportOptions& o) {
  check_stl_options(cmd, o);
  const Scene scene = load_scene(o.scene);
  check_output_dir(o.out, "export");
  const PackRun run = bed_for_stl(scene, o);
  print_analysis_warnings(run.analysis);
  const WallSet walls = build_walls(scene);
  const porosity::TreatedBed bed = porosity::treat_contacts(run.packing, walls, run.analysis, o.treatment);
  OutputDir dir(o.out, "export");
  const nlohmann::json manifest = write_stl_export(dir, walls, bed, run.analysis, o.stl);
  dir.commit();
  print_stl_summary(manifest, o.out);
}

void run_liggghts_export(const CLI::App& cmd, const ExportOptions& o) {
  for (const std::string& name : kStlOnly)
    if (cmd.count(name)) throw InputError(name, "only for `export stl`");
  const Scene scene = load_scene(o.scene);
  const fs::path out(o.out);
  check_output_dir(o.out, "export");
  OutputDir dir(o.out, "export");
  const LiggghtsInsertion insertion = o.insertion.empty()        ? default_liggghts_insertion(scene)
                                       : o.insertion == "per-size" ? LiggghtsInsertion::per_size
                                                                   : LiggghtsInsertion::largest;
  write_liggghts_deck(scene, draw_radii(scene), dir.directory(""), insertion);
  dir.commit();
  if (scene.dem.sleeping)
    std::cerr << "packbed: warning: dem.sleeping has no LIGGGHTS counterpart: the deck integrates every sphere "
                 "(compare it with a dem run without sleeping)\n";
  std::cout << "LIGGGHTS 3.8 deck written to " << (out / "in.packbed").string() << "\n"
            << "run: cd " << out.string() << " && mpirun -np 2 liggghts -in in.packbed\n"
            << "then: packbed analyse " << (out / "packing.dump").string() << " <same scene options> --out DIR\n";
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "write the scene as an input deck for another code (liggghts), or walls and bed as STL for CFD (stl)");
  cmd->add_option("format", options->format,
                  "liggghts: LIGGGHTS 3.8 deck; stl: STL solids (walls/*.stl, particles.stl) and stl.json")
      ->required()
      ->check(CLI::IsMember({"liggghts", "stl"}));
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--out", options->out, "directory for the output (new, empty, or an earlier export)")->required();
  add_stl_options(*cmd, *options);
  cmd->add_option("--insertion", options->insertion,
                  "liggghts: per-size (each size class kept clear of the walls by its own radius, as packbed "
                  "inserts; the default for a rain) or largest (every sphere by the largest radius; a cloud's only way)")
      ->check(CLI::IsMember({"per-size", "largest"}));
  cmd->callback([options, cmd] {
    if (options->format == "stl") run_stl_export(*cmd, *options);
    else run_liggghts_export(*cmd, *options);
  });
}

}  // namespace packbed
