#pragma once
// The frame parameters as the shaders' uniform block (std140) sees them: frame_params.glsl
// declares the same layout. The shading parameters are in gpu_shading_params.h.
#include <cs/geom/camera.h>

#include <cs/render/render_settings.h>

#include "gpu_shading_params.h"

namespace cs::render::gl {

struct GpuFrameParams {
  Vec4f eye, right, up, back, projection, viewport, light, depth_range;
  Vec4f pattern_eye, pattern_back, pattern_up;  // RenderSettings::pattern_camera (PatternFrame)
};
static_assert(sizeof(GpuFrameParams) == 11 * 16);

[[nodiscard]] GpuFrameParams pack_frame(const geom::Camera& camera, const geom::CameraFrame& frame,
                                        const PatternFrame& pattern, int width, int height, double sample_x,
                                        double sample_y, double near, double far,
                                        double aa_min_spacing_px);

}  // namespace cs::render::gl
