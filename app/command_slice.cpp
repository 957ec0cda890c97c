// `packbed slice FILE [scene options] [--z Z] [--angle DEG] --out DIR`: the cross-sections of a packing
// read from a file (the readers of `packbed analyse`) as DIR/slice.svg, at height Z or at mid-bed.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "core/output_dir.hpp"
#include "core/packing_io.hpp"
#include "porosity/analysis.hpp"
#include "porosity/plane_section.hpp"
#include "report/slice_svg.hpp"

namespace packbed {
namespace {

// A height given with --z must lie in the container, floor to top.
void check_height(double z, const Scene& scene) {
  const double top = scene.container.height;
  if (!(z >= 0.0 && z <= top))
    throw InputError("--z", "z = " + number_text(z) + " m is outside the container (z = 0 .. " + number_text(top) +
                                " m, the floor to the top)");
}

// Mid-bed is the analysis's rule (the middle of its levelled bed span), so the analysis decides it;
// only the stages its tables need are run.
double mid_bed_height(const Packing& packing, const Scene& scene) {
  try {
    return porosity::mid_bed(analyse(packing, scene, table_analysis()));
  } catch (const InputError& e) {
    throw InputError("--z", std::string("no mid-bed to default to, the bed could not be analysed (") + e.what() +
                                "); give the height with --z");
  }
}

}  // namespace

void add_slice_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string file, out;
    std::optional<double> z, angle;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("slice", "cross-sections of a packing read from a file, as slice.svg");
  cmd->add_option("file", options->file, "particles: CSV x,y,z,r, LIGGGHTS/LAMMPS dump, or x y z r")->required();
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--z", options->z,
                  "height of the horizontal section [m] (default: mid-bed, the middle of the analysis's levelled bed span)");
  cmd->add_option("--angle", options->angle,
                  "angle of the vertical section's plane from +x [degrees] (default: 0 without plates, else between "
                  "two plates)");
  cmd->add_option("--out", options->out, "write slice.svg here (new, empty, or an earlier slice)")->required();
  cmd->callback([options] {
    const Scene scene = load_scene(options->scene);
    if (options->z) check_height(*options->z, scene);
    if (options->angle && !std::isfinite(*options->angle)) throw InputError("--angle", "must be a finite angle in degrees");
    check_output_dir(options->out, "slice");
    const Packing packing = read_packing(options->file);
    if (packing.size() == 0) throw InputError(options->file, "no particles in the file");
    const double z = options->z ? *options->z : mid_bed_height(packing, scene);
    const double angle = options->angle ? *options->angle * M_PI / 180 : porosity::default_section_angle(scene);
    const SliceFigure figure = slice_figure(packing, scene, z, angle, options->z ? "" : "mid-bed");
    OutputDir out(options->out, "slice");
    out.file("slice.svg") << slice_svg(figure);
    out.commit();
    std::cout << "slice at z = " << number_text(z * 1e3, 4) << " mm" << (options->z ? "" : " (mid-bed)") << ": "
              << figure.horizontal.discs.size() << " discs, porosity " << number_text(figure.horizontal.porosity, 4)
              << " in the plane; written to " << out.path() << "/slice.svg\n";
  });
}

}  // namespace packbed
