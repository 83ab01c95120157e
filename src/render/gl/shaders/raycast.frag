// Ray casting of an analytic surface: one exact hit per pixel, then the shading of core.
void main() {
  vec3 o, d;
  primary_ray(gl_FragCoord.xy, o, d);
  float t;
  vec3 n;
  bool hit = hit_surface(o, d, t, n);
  vec2 levels = aa_levels(n, d, hit);
  if (!hit) discard;
  write_hit(n, d, t, levels);
  // Depth for compositing with meshes: distance along the view axis mapped to [0, 1].
  float z = t * dot(d, -F.back.xyz);
  gl_FragDepth = clamp((z - F.depth_range.x) / (F.depth_range.y - F.depth_range.x), 0.0, 1.0);
}
