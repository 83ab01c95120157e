#pragma once
// The shading and frame parameters as the shaders' uniform blocks (std140) see them:
// shaders/shading_params.glsl and frame_params.glsl declare the same layout. Packed from
// core::ShadingParams, so core and the shaders read one parameter struct.
#include <cstdint>

#include <cs/core/shading_params.h>
#include <cs/geom/camera.h>

#include <cs/render/render_settings.h>

namespace cs::render::gl {

struct alignas(16) Vec4f {
  float x = 0, y = 0, z = 0, w = 0;
};
struct alignas(16) IVec4 {
  std::int32_t x = 0, y = 0, z = 0, w = 0;
};

struct GpuMapping {
  Vec4f shape;  // profile kind, width, spacing, last index
  Vec4f gap;    // gap colour, support of the prototype
  IVec4 lists;  // weight count, colour count, first row in the list texture, max level
};

struct GpuShadingParams {
  IVec4 modes, flags;
  Vec4f phong, phong_colour, cool, warm, object, cool_warm_ab, cycle_terms, hatch_terms, silhouette;
  GpuMapping g_c, g_h;
};
static_assert(sizeof(GpuMapping) == 48);
static_assert(sizeof(GpuShadingParams) == 11 * 16 + 2 * 48);

struct GpuFrameParams {
  Vec4f eye, right, up, back, projection, viewport, light, depth_range;
  Vec4f pattern_eye, pattern_back, pattern_up;  // RenderSettings::pattern_camera (PatternFrame)
};
static_assert(sizeof(GpuFrameParams) == 11 * 16);

// `lut` selects table lookups; the list texture keeps g_c's lists in rows 0-1, g_h's in 2-3.
[[nodiscard]] GpuShadingParams pack_shading(const core::ShadingParams& p, bool lut);
[[nodiscard]] GpuFrameParams pack_frame(const geom::Camera& camera, const geom::CameraFrame& frame,
                                        const PatternFrame& pattern, int width, int height, double sample_x,
                                        double sample_y, double near, double far,
                                        double aa_min_spacing_px);

}  // namespace cs::render::gl
