// The shading parameters, packed from core::ShadingParams by gpu_shading_params.cpp (std140;
// the C++ twin is GpuShadingParams in gpu_shading_params.h: change both together). With
// CS_CONSTANT_PARAMS defined (ParaView's shader replacements and plugin,
// paraview_shaders.cpp) P is a constant of that value instead of a uniform block.
struct Mapping {
  vec4 shape;   // x: profile (0 hat, 1 box, 2 gauss, 3 ramp), y: width, z: spacing, w: last index
  vec4 gap;     // rgb: gap colour, w: support of the prototype
  ivec4 lists;  // x: weight count, y: colour count, z: first row in the list texture, w: max level
};

struct ShadingParams {
  ivec4 modes;       // x: pattern (0 none, 1 cycle, 2 hatched, 3 zebra), y: base (0 none, 1 phong, 2 coolwarm),
                     // z: highlights, w: hatch combine (0 modulate, 1 add)
  ivec4 flags;       // x: arccos, y: silhouettes, z: eval (0 direct, 1 lut), w: zebra tubes vertical
  vec4 phong;        // ka, kd, ks, ns
  vec4 phong_colour;
  vec4 cool, warm, object;
  vec4 cool_warm_ab; // a, b
  vec4 cycle_terms;  // strength, lambert weight
  vec4 hatch_terms;  // strength
  vec4 silhouette;   // rgb colour, w: threshold
  Mapping g_c;
  Mapping g_h;
};

#ifdef CS_CONSTANT_PARAMS
const ShadingParams P = CS_CONSTANT_PARAMS;
#else
layout(std140, binding = 0) uniform ShadingBlock { ShadingParams P; };
#endif
