#pragma once
// The scene's curves as screen-aligned ribbons over the surfaces: every pixel a ribbon
// covers is shaded by core's curve model (Eq. 7, Eq. 8) with the tangent interpolated along
// the segment, hidden behind nearer surfaces and nearer ribbons, anti-aliased at its edges.
#include <vector>

#include <cs/core/shading_model.h>
#include <cs/geom/scene.h>

#include "cs/render/frame.h"
#include "cs/render/render_settings.h"

namespace cs::render {

// `surface_depth`: per pixel the view depth of the surface there (infinity where none).
// Writes colours and, where a ribbon covers at least half a pixel, the AOVs (NX, NY, NZ
// hold the curve's unit tangent). `curve_depth` (if given, one a pixel): set to the view
// depth of the nearest ribbon or halo where one covers the pixel (as GL's depth buffer), so
// volumes composited afterwards stop at the curves.
void draw_curves(Frame& frame, const std::vector<float>& surface_depth, const geom::Scene& scene,
                 const RenderSettings& settings, const core::ShadingModel& model,
                 std::vector<float>* curve_depth = nullptr);

}  // namespace cs::render
