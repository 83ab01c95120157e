#pragma once
// cycleshade's shading for ParaView's "Shader Replacements" (docs/paraview.md): our own
// GLSL (shading_params, mapping, shading.glsl) with the parameters packed by the gl
// backend's packer and baked in as constants, spliced into VTK's polydata fragment shader
// at its named tags. Made for ParaView 5.11 (VTK 9.2, Debian 12): the tags and VTK's
// variable names it uses (normalVCVSOutput, vertexVC, cameraParallel, diffuseColor,
// opacity) are VTK internals that other versions may rename.
#include <string>
#include <vector>

#include <cs/core/shading_params.h>

namespace cs::render {

inline constexpr const char* kParaViewVersion = "5.11";

struct ShaderReplacement {
  std::string type;         // "fragment"
  std::string original;     // VTK's tag, e.g. "//VTK::Light::Impl"
  std::string replacement;  // keeps the tag, so that VTK's own code there stays
};

struct ParaViewShading {
  core::ShadingParams params;
  core::Vec3 light{0.5, 0.7, 1.0};  // towards the light in camera space (fixed to the camera)
  double aa_spacing_px = 8.0;       // anti-aliasing as RenderSettings::aa_min_spacing_px; 0: off
  // The ParaView plugin's mapper sets the light each frame (it may be fixed to the world):
  // then it is the uniform kParaViewLightUniform, and `light` is not used.
  bool light_uniform = false;
};

inline constexpr const char* kParaViewLightUniform = "cs_light_vc";  // vec3, unit, camera space

// Surfaces (N-based: cycle, hatched, zebra, or plain illumination). Throws
// std::invalid_argument if the parameters do not pass core::validate.
[[nodiscard]] std::vector<ShaderReplacement> paraview_surface_replacements(const ParaViewShading& s);

// Lines (T-based: Eq. 7 and 8, the illuminated lines' diffuse term), for polylines whose
// point normals are their unit tangents (docs/paraview.md). Throws as the surfaces' do.
[[nodiscard]] std::vector<ShaderReplacement> paraview_line_replacements(const ParaViewShading& s);

}  // namespace cs::render
