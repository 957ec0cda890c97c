// The `packbed` command line: the root pack run and every subcommand, and the exit codes of errors.
#include "app/command_line.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.hpp"
#include "app/pack_run.hpp"
#include "core/input_error.hpp"

namespace packbed {

int run_command_line(const std::vector<std::string>& args) {
  CLI::App app{"packbed: pack spheres into cylinders with concentric inserts and radial plates, "
               "measure porosity"};
  app.name("packbed");  // parse(args) has no argv[0] to take it from
  app.set_version_flag("--version", std::string("packbed ") + PACKBED_VERSION);
  PackCommand pack;
  pack.method = packing_methods().front().name;
  pack.args = args;
  int subcommand_exit = 0;
  add_scene_options(app, pack.scene);
  app.add_option("--method", pack.method, "packer: " + packing_methods_help())
      ->check(CLI::IsMember(packing_method_names()));
  add_threads_option(app, pack.threads, "threads (0 = all cores)");
  app.add_option("--out", pack.out, "write particles, report and profiles into this directory");
  app.add_option("--repeat", pack.repeat,
                 "pour K times with seeds seed .. seed+K-1, spread over the cores; report.json porosity.ensemble "
                 "has the mean, std and standard error over the seeds (the other seeds' files go to seed_S/)");
  app.add_option("--checkpoint-every", pack.checkpoint_every,
                 "dem with --out: save the pour every SECONDS of wall time (default 300; 0 = never) and on "
                 "SIGINT/SIGTERM, beside DIR; `packbed resume DIR` continues it");
  app.add_flag("--resume", pack.resume, "continue from the checkpoint of --out (what `packbed resume` runs)")->group("");
  add_check_command(app);
  add_analyse_command(app);
  add_compare_command(app);
  add_sweep_command(app);
  add_calibrate_command(app);
  add_export_command(app);
  add_slice_command(app);
  add_estimate_command(app);
  add_resume_command(app, run_command_line, subcommand_exit);
  app.require_subcommand(0, 1);

  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    app.parse(reversed);
    pack.checkpoint_every_given = app.count("--checkpoint-every") > 0;
    if (app.get_subcommands().empty()) return run_pack(pack);
    return subcommand_exit;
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

}  // namespace packbed
