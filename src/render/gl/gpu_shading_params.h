#pragma once
// The shading parameters as the shaders see them: shaders/shading_params.glsl declares the
// same layout (std140, or a constant for ParaView). Packed from core::ShadingParams, so
// core and the shaders read one parameter struct. No GL here: the gl backend and the
// ParaView plugin share it.
#include <cstdint>

#include <cs/core/shading_params.h>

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

// Packing helpers, shared with gpu_params.cpp.
inline Vec4f v4(double x, double y = 0, double z = 0, double w = 0) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w)};
}
inline Vec4f v4(const core::Rgb& c, double w = 0) { return v4(c.r, c.g, c.b, w); }

// `lut` selects table lookups; the list texture keeps g_c's lists in rows 0-1, g_h's in 2-3.
[[nodiscard]] GpuShadingParams pack_shading(const core::ShadingParams& p, bool lut);

}  // namespace cs::render::gl
