#pragma once
// slice.svg: the bed's cross-sections as one standalone SVG, like the paper's figures. Left, the
// horizontal section (discs coloured by size class, walls to scale, each cell's porosity in the
// plane); right, the vertical section through the axis (discs, walls as rectangles). Each panel marks
// the other's plane with a dashed line; a legend, a scale bar in mm and titles with the height.
//
// Drawing coordinates are millimetres inside each panel's group (<g id="horizontal">, <g id="vertical">,
// y up), and every sphere cut is one <circle class="disc">: the file can be measured as it is drawn.
#include <cstddef>
#include <string>
#include <vector>

#include "core/packing.hpp"
#include "core/scene.hpp"
#include "porosity/plane_section.hpp"

namespace packbed {

struct SliceFigure {
  std::string scene_name;
  std::vector<double> class_diameters;  // [m] the scene's size classes, for the legend
  porosity::HorizontalSection horizontal;
  porosity::VerticalSection vertical;
  std::string height_note;              // e.g. "mid-bed": how the height was chosen, in the title
};

// The sections of `packing` at height z and through the axis at `angle` [rad].
SliceFigure slice_figure(const Packing& packing, const Scene& scene, double z, double angle,
                         const std::string& height_note);

std::string slice_svg(const SliceFigure& figure);

}  // namespace packbed
