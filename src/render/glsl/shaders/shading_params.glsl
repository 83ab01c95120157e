// The shading parameters (struct ShadingParams of gpu_layout.glsl, generated from
// src/render/glsl/gpu_layout.txt; packed from core::ShadingParams by gpu_shading_params.cpp).
// With CS_CONSTANT_PARAMS defined (ParaView's shader replacements and plugin,
// paraview_shaders.cpp) P is a constant of that value instead of a uniform block.
#ifdef CS_CONSTANT_PARAMS
const ShadingParams P = CS_CONSTANT_PARAMS;
#else
layout(std140, binding = 0) uniform ShadingBlock { ShadingParams P; };
#endif
