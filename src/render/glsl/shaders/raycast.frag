// Ray casting of an analytic surface: one exact hit per pixel, then the shading of core.
uniform mat4 view_projection;
void main() {
  vec3 o, d;
  primary_ray(gl_FragCoord.xy, o, d);
  float t;
  vec3 n;
  bool hit = hit_surface(o, d, t, n);
  vec2 levels = aa_levels(n, d, o + t * d, hit);
  if (!hit) discard;
  write_hit(n, d, o + t * d, t, levels);
#if CS_ANALYSIS
  vec2 k;
  vec3 d1;
  bool known = surface_curvature(o + t * d, n, k, d1);
  write_analysis(n, d, known, k, d1);
#endif
  // The depth the rasteriser would give this point, so meshes and analytic surfaces
  // occlude each other while meshes keep early depth testing.
  vec4 clip = view_projection * vec4(o + t * d, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
}
