#pragma once
// A picture of a parameter set's mapping functions, for choosing parameters: g_c over
// alpha in [0, pi] (top), g_h over its angle (middle), and the 2D anti-aliasing table of g_c
// as colours (bottom: alpha to the right, level lambda downwards from 0).
#include <vector>

#include <cs/core/shading_params.h>

namespace cs::render {

struct PlotImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // row 0 at the top
};

// width >= 64, height >= 96.
[[nodiscard]] PlotImage plot_mapping_functions(const core::ShadingParams& params, int width, int height);

}  // namespace cs::render
