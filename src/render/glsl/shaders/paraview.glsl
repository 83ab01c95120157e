// cycleshade's shading in ParaView 5.11's (VTK 9.2's) polydata fragment shader, where
// paraview_shaders.cpp inserts it after shading_params, mapping and shading.glsl. VTK's view
// coordinates (VC) are our camera space: x right, y up, z towards the viewer, so the image's
// up is (0, 1, 0) and a light fixed to the camera is its camera-space direction. It uses
// VTK's own names: vertexVC, cameraParallel, normalVCVSOutput.

// V at a fragment seen from VTK's camera.
vec3 cs_view_vector(vec3 vertex_vc) { return cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vertex_vc); }

// Anti-aliasing levels (outputs.glsl's aa_levels) from the screen-space rate of the pattern
// arguments; in uniform control flow (VTK's UniformFlow::Impl). CS_AA_SPACING_PX 0: off.
vec2 cs_aa_levels(vec3 n, vec3 vertex_vc) {
  if (CS_AA_SPACING_PX <= 0.0) return vec2(0.0);
  vec2 a = pattern_arguments(n, CS_LIGHT, cs_view_vector(vertex_vc), vec3(0.0, 1.0, 0.0)).yz;
  vec2 dx = dFdx(a), dy = dFdy(a);
  vec2 rate = sqrt(dx * dx + dy * dy);
  return vec2(level_from_rate(P.g_c, rate.x, CS_AA_SPACING_PX), level_from_rate(P.g_h, rate.y, CS_AA_SPACING_PX));
}

// The colour of a surface fragment: VTK's (scalar or solid) colour tints the base as a CAD
// part's colour does (core::tinted), white leaves our colours as they are.
vec4 cs_surface_colour(vec3 n, vec3 vertex_vc, vec2 levels, vec3 tint, float opacity) {
  Terms t = shade_tinted(n, CS_LIGHT, cs_view_vector(vertex_vc), vec3(0.0, 1.0, 0.0), levels, tint);
  return vec4(t.colour, opacity);
}

// Lines (streamlines): their unit tangent T comes in as VTK's normal (docs/paraview.md: a
// Calculator with Result Normals makes the tangent array the normals), so that VTK lights
// them and declares vertexVC. T's sign does not matter to Eq. 7 and 8.
vec2 cs_line_aa_levels(vec3 t, vec3 vertex_vc) {
  if (CS_AA_SPACING_PX <= 0.0) return vec2(0.0);
  vec4 a = curve_pattern_arguments(t, CS_LIGHT, cs_view_vector(vertex_vc), vec3(0.0, 1.0, 0.0));
  vec2 dx = dFdx(a.yz), dy = dFdy(a.yz);
  vec2 rate = sqrt(dx * dx + dy * dy);
  return vec2(level_from_rate(P.g_c, rate.x, CS_AA_SPACING_PX), level_from_rate(P.g_h, rate.y, CS_AA_SPACING_PX));
}

vec4 cs_line_colour(vec3 t, vec3 vertex_vc, vec2 levels, vec3 tint, float opacity) {
  Terms c = shade_curve(t, CS_LIGHT, cs_view_vector(vertex_vc), vec3(0.0, 1.0, 0.0), levels, tint);
  return vec4(c.colour, opacity);
}
