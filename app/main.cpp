// packbed: packed beds of spheres in cylinders with inserts. Parse -> load scene -> run -> write.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "core/input_error.hpp"
#include "core/output_dir.hpp"

int main(int argc, char** argv) {
  using namespace packbed;
  CLI::App app{"packbed: pack spheres into cylinders with concentric inserts and radial plates, "
               "measure porosity"};
  app.set_version_flag("--version", std::string("packbed ") + PACKBED_VERSION);
  SceneOptions scene;
  std::string method = packing_methods().front().name, out;
  int threads = 0, repeat = 1;
  add_scene_options(app, scene);
  app.add_option("--method", method, "packer: " + packing_methods_help())
      ->check(CLI::IsMember(packing_method_names()));
  add_threads_option(app, threads, "threads (0 = all cores)");
  app.add_option("--out", out, "write particles, report and profiles into this directory");
  app.add_option("--repeat", repeat,
                 "pour K times with seeds seed .. seed+K-1, spread over the cores; report.json porosity.ensemble "
                 "has the mean, std and standard error over the seeds (the other seeds' files go to seed_S/)");
  add_check_command(app);
  add_analyse_command(app);
  add_compare_command(app);
  add_sweep_command(app);
  add_calibrate_command(app);
  add_export_command(app);
  add_slice_command(app);
  add_estimate_command(app);
  app.require_subcommand(0, 1);

  install_stage_cleanup();
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) return run_pack(scene, method, threads, out, repeat);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "packbed: error: " << e.what() << " (see packbed --help)\n";
    return 2;
  } catch (const RunFailure& e) {
    std::cerr << "packbed: error: " << e.what() << "\n";
    return e.exit_code;
  } catch (const InputError& e) {
    std::cerr << "packbed: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "packbed: failed: " << e.what() << "\n";
    return 1;
  }
}
