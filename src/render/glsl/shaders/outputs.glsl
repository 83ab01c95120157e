// The frame's attachments: colour and AOVs, read back by gl_renderer.cpp.
layout(location = 0) out vec4 out_colour;  // rgb, mask
layout(location = 1) out vec4 out_terms;   // s_c, s_h, fade, alpha
layout(location = 2) out vec4 out_normal;  // ndotl, nx, ny, nz
layout(location = 3) out vec4 out_depth;   // depth along the view direction; yzw: k1's direction
#if CS_ANALYSIS
layout(location = 4) out vec4 out_analysis;  // k1, k2, sin(draft), light (curvature.glsl)
#endif

// The normal turned to face the viewer.
vec3 facing(vec3 n, vec3 dir) { return dot(n, dir) > 0.0 ? -n : n; }

// Anti-aliasing levels of g_c and g_h from the screen-space rate of their arguments
// (core::level_from_rate; the CPU renderer takes the same fine differences). Must be
// called in uniform control flow: before any discard.
vec2 aa_levels(vec3 n, vec3 dir, vec3 point, bool hit) {
#if !CS_AA
  return vec2(0.0);
#else
  vec2 a = hit ? pattern_arguments(facing(n, dir), F.light, pattern_view(point, dir), F.pattern_up).yz
              : vec2(0.0);
  vec2 dx = dFdxFine(a), dy = dFdyFine(a);
  vec2 rate = sqrt(dx * dx + dy * dy);  // gradient length per argument, as pattern_levels.cpp
  return vec2(level_from_rate(P.g_c, rate.x, F.aa_spacing_px), level_from_rate(P.g_h, rate.y, F.aa_spacing_px));
#endif
}

// Shades a hit at `point` with normal `n` (any orientation) seen along `dir` at parameter t.
void write_hit(vec3 n, vec3 dir, vec3 point, float t, vec2 levels) {
  n = facing(n, dir);
  Terms s = shade(n, F.light, pattern_view(point, dir), F.pattern_up, levels);
#if CS_LOCKED_SILHOUETTES
  if (dot(n, -dir) < F.locked_silhouette) s.colour = P.silhouette_colour;  // locked: the camera's silhouettes
#endif
  out_colour = vec4(s.colour, 1.0);
#if CS_AOVS
  out_terms = vec4(s.s_c, s.s_h, s.fade, s.alpha);
  out_normal = vec4(s.n_dot_l, n);
  out_depth = vec4(t * dot(dir, -F.back), 0.0, 0.0, 0.0);
#endif
}
