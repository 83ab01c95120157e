#pragma once
// A curvature or draft map's colours, the same for both backends: each sample's value and
// light (0: no analysed surface there, its colour is already in the frame), the colour
// range as given or from the pixels' centre samples, and the colours through core.
#include <utility>
#include <vector>

#include "cs/render/frame.h"
#include "cs/render/render_settings.h"

namespace cs::render {

// The colour range of a curvature map: as given, or the automatic one of the analysed
// samples among the first of every `spp` (the pixels' centre samples); {0, 1} for draft.
[[nodiscard]] std::pair<double, double> map_range(const RenderSettings& s, const std::vector<float>& value,
                                                  const std::vector<float>& light, int spp);
// An analysed sample's colour: its value through core::analysis_colour, times its light.
[[nodiscard]] core::Rgb map_colour(double value, double light, std::pair<double, double> range,
                                   const RenderSettings& s);

// Adds the analysed samples' colours (value through core::analysis_colour, times the light),
// each 1/spp of its pixel, to frame.rgb, which holds the other samples' share; sets
// frame.analysis_range for curvature maps. `value` and `light` hold spp samples a pixel,
// the centre sample first.
void add_map_colours(Frame& frame, const RenderSettings& s, const std::vector<float>& value,
                     const std::vector<float>& light);

}  // namespace cs::render
