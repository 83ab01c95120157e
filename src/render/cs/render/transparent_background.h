#pragma once
// A render over a transparent background (a PNG with alpha, for a report or a slide).
#include <vector>

#include "cs/render/line_overlay.h"

namespace cs::render {

// render_with_lines twice, over black and over white: a pixel's coverage (Frame::alpha) is
// 1 - (white - black) and its colour black / coverage. That is exact for everything blended
// over the background (an edge pixel's samples, anti-aliased lines and curves), on any
// backend, at twice the time. AOVs come from the render over black.
[[nodiscard]] Frame render_transparent(Renderer& renderer, const geom::Scene& scene, RenderSettings settings,
                                       const LineStyle& style);

}  // namespace cs::render
