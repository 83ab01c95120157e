#pragma once
// A curvature or draft map's colours, the same for both backends: each sample's value and
// light (0: no analysed surface there, its colour is already in the frame), the colour
// range as given or from the pixels' centre samples, and the colours through core.
#include <vector>

#include "cs/render/frame.h"
#include "cs/render/render_settings.h"

namespace cs::render {

// Adds the analysed samples' colours (value through core::analysis_colour, times the light),
// each 1/spp of its pixel, to frame.rgb, which holds the other samples' share; sets
// frame.analysis_range for curvature maps. `value` and `light` hold spp samples a pixel,
// the centre sample first.
void add_map_colours(Frame& frame, const RenderSettings& s, const std::vector<float>& value,
                     const std::vector<float>& light);

}  // namespace cs::render
