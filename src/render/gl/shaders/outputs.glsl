// The frame's attachments: colour and AOVs, read back by gl_renderer.cpp.
layout(location = 0) out vec4 out_colour;  // rgb, mask
layout(location = 1) out vec4 out_terms;   // s_c, s_h, fade, alpha
layout(location = 2) out vec4 out_normal;  // ndotl, nx, ny, nz
layout(location = 3) out vec4 out_depth;   // depth along the view direction

// Shades a hit with normal `n` (any orientation) seen along `dir` at parameter t.
void write_hit(vec3 n, vec3 dir, float t) {
  vec3 v = -dir;
  if (dot(n, v) < 0.0) n = -n;  // the side facing the viewer
  vec2 levels = vec2(0.0);
  Terms s = shade(n, F.light.xyz, v, F.up.xyz, levels);
  out_colour = vec4(s.colour, 1.0);
  out_terms = vec4(s.s_c, s.s_h, s.fade, s.alpha);
  out_normal = vec4(s.n_dot_l, n);
  out_depth = vec4(t * dot(dir, -F.back.xyz), 0.0, 0.0, 0.0);
}
