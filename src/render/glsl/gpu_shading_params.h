#pragma once
// The shading parameters as the shaders see them: GpuShadingParams, generated with its GLSL
// twin from src/render/glsl/gpu_layout.txt (gpu_layout.h), packed here from
// core::ShadingParams, so core and the shaders read one parameter struct. No GL here: the gl
// backend and the ParaView plugin share it.
#include <cs/core/shading_params.h>

#include "gpu_layout.h"  // generated at build time

namespace cs::render::gl {

// Packing helpers, shared with gpu_params.cpp.
inline Vec3f v3(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}
inline Vec3f v3(const core::Vec3& v) { return v3(v.x, v.y, v.z); }  // also a core::Rgb

// `lut` selects table lookups; the list texture keeps g_c's lists in rows 0-1, g_h's in 2-3.
[[nodiscard]] GpuShadingParams pack_shading(const core::ShadingParams& p, bool lut);

}  // namespace cs::render::gl
