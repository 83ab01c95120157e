#pragma once
// The frame parameters as the shaders' uniform block sees them: GpuFrameParams, generated with
// its GLSL twin from src/render/glsl/gpu_layout.txt. The shading parameters are in
// gpu_shading_params.h.
#include <cs/geom/camera.h>

#include <cs/render/render_settings.h>

#include "../glsl/gpu_shading_params.h"

namespace cs::render::gl {

[[nodiscard]] GpuFrameParams pack_frame(const geom::Camera& camera, const geom::CameraFrame& frame,
                                        const PatternFrame& pattern, int width, int height, double sample_x,
                                        double sample_y, double near, double far,
                                        double aa_min_spacing_px);

}  // namespace cs::render::gl
