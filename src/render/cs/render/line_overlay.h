#pragma once
// Lines drawn over a rendered frame (CAD edges coloured by continuity), hidden where a
// surface lies in front of them. The same pass serves every backend, so their lines agree.
#include <vector>

#include <cs/geom/camera.h>
#include <cs/geom/scene.h>

#include "cs/render/frame.h"
#include "cs/render/renderer.h"

namespace cs::render {

struct LineStyle {
  double width_px = 1.5;
  // A line point counts as visible when it is at most this far (world units) behind the
  // surface seen in its pixel: lines lie on surfaces that are only tessellated.
  double depth_tolerance = 0;
};

// Draws `lines` into frame.rgb, anti-aliased. The frame must hold the Depth AOV (throws
// std::invalid_argument otherwise); pixels without a surface have depth 0.
void draw_lines(Frame& frame, const geom::Camera& camera, const std::vector<geom::Polyline>& lines,
                const LineStyle& style);

// renderer.render(scene, settings) with the scene's lines drawn over it (the depth channel
// they need is rendered and left out again unless `settings` asks for it).
[[nodiscard]] Frame render_with_lines(Renderer& renderer, const geom::Scene& scene, RenderSettings settings,
                                      const LineStyle& style);

}  // namespace cs::render
