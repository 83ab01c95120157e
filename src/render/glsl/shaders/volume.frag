// Direct volume rendering and maximum intensity projection of one volume over what the
// frame holds (surfaces, meshes, curves): the GLSL twin of cpu/volume_pass.cpp, blended by
// gl_renderer.cpp (DVR: premultiplied over, MIP: maximum). Each ray ends at the frame's depth.
uniform vec4 volume_to_index[3];  // rows of world_to_index
uniform ivec3 volume_dims;
uniform int volume_mode;          // 0 DVR, 1 MIP
uniform float volume_step;        // voxels between samples
uniform vec2 gradient_ramp;       // DVR shading fades in between these gradient magnitudes (per voxel / window)
uniform vec2 transfer_window;     // lo, hi of the transfer function
uniform int transfer_points;
uniform sampler2D transfer;       // unit 6: row 0 (rgb, opacity), row 1 (position in [0, 1]) per point
uniform sampler2D scene_depth;    // unit 7: the frame's window depth
uniform mat4 inverse_view_projection;
uniform int sample_index;

// geom::TransferFunction::at: piecewise linear between the control points.
vec4 transfer_at(float value) {
  float x = clamp((value - transfer_window.x) / (transfer_window.y - transfer_window.x), 0.0, 1.0);
  if (!(x == x) || x <= texelFetch(transfer, ivec2(0, 1), 0).x) return texelFetch(transfer, ivec2(0, 0), 0);
  int last = transfer_points - 1;
  if (x > texelFetch(transfer, ivec2(last, 1), 0).x) return texelFetch(transfer, ivec2(last, 0), 0);
  int lo = 0, hi = last;  // at[lo] < x <= at[hi]
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (x <= texelFetch(transfer, ivec2(mid, 1), 0).x) hi = mid; else lo = mid;
  }
  float a = texelFetch(transfer, ivec2(lo, 1), 0).x, b = texelFetch(transfer, ivec2(hi, 1), 0).x;
  return mix(texelFetch(transfer, ivec2(lo, 0), 0), texelFetch(transfer, ivec2(hi, 0), 0), (x - a) / (b - a));
}

// render::volume_jitter, bit for bit.
float volume_jitter(int x, int y, int k) {
  uint h = uint(x) * 1973u + uint(y) * 9277u + uint(k) * 26699u;
  h = h * 747796405u + 2891336453u;
  h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
  h = (h >> 22u) ^ h;
  return float(h >> 8u) / 16777216.0;
}

vec3 index_point(vec3 p, float w) {
  return vec3(dot(volume_to_index[0], vec4(p, w)), dot(volume_to_index[1], vec4(p, w)), dot(volume_to_index[2], vec4(p, w)));
}

void main() {
  vec3 wo, wd;
  primary_ray(gl_FragCoord.xy, wo, wd);
  float t_limit = 1e30;
  float depth = texelFetch(scene_depth, ivec2(gl_FragCoord.xy), 0).r;
  if (depth < 1.0) {
    vec4 p = inverse_view_projection * vec4(2.0 * gl_FragCoord.xy / F.size - 1.0, 2.0 * depth - 1.0, 1.0);
    t_limit = dot(p.xyz / p.w - wo, wd);
  }
  vec3 o = index_point(wo, 1.0), d = index_point(wd, 0.0);
  float lo = 0.0, hi = t_limit;
  if (!volume_clip(o, d, volume_dims, lo, hi)) discard;
  float dt = volume_step / length(d);
  if (volume_mode == 1) {
    float best = -1e38;
    bool any = false;
    for (float t = lo; t <= hi; t += dt) {
      vec3 g = o + t * d;
      if (volume_inside(g, volume_dims)) best = max(best, volume_filtered(g, volume_dims)), any = true;
    }
    vec3 g = o + hi * d;
    if (volume_inside(g, volume_dims)) best = max(best, volume_filtered(g, volume_dims)), any = true;
    if (!any) discard;
    out_colour = vec4(transfer_at(best).rgb, 0.0);  // blended by maximum; the mask keeps its value
    return;
  }
  int y_from_top = int(F.size.y) - 1 - int(gl_FragCoord.y);
  float jitter = volume_jitter(int(gl_FragCoord.x), y_from_top, sample_index);
  float window = transfer_window.y - transfer_window.x;
  vec3 colour = vec3(0.0);
  float alpha = 0.0;
  float start = lo + jitter * dt;
  for (int k = 0; k < 1000000 && alpha < 0.995; ++k) {
    float t = start + float(k) * dt;
    if (t > hi) break;
    vec3 g = o + t * d;
    if (!brick_matters(g)) {  // a transparent brick: on to the lattice's first sample past it
      k = max(k, int(ceil((brick_exit(o, d, t) - start) / dt - 1e-3)) - 1);
      continue;
    }
    if (!volume_inside(g, volume_dims)) continue;
    vec3 gi;
    vec4 c = transfer_at(volume_filtered_value_gradient(g, volume_dims, gi));
    if (c.a <= 0.0) continue;
    float a = 1.0 - pow(1.0 - c.a, volume_step);  // opacity is per voxel of path
    vec3 shaded = c.rgb;
    float w = smoothstep(gradient_ramp.x, gradient_ramp.y, length(gi) / window);
    if (w > 0.0) {
      vec3 n = normalize(volume_world_gradient(gi, volume_to_index[0], volume_to_index[1], volume_to_index[2]));
      if (dot(n, wd) > 0.0) n = -n;  // towards the viewer
      vec3 v = pattern_view(wo + t * wd, wd);
      shaded = (1.0 - w) * c.rgb + w * shade_tinted(n, F.light, v, F.pattern_up, vec2(0.0), c.rgb).colour;
    }
    colour += (1.0 - alpha) * a * shaded;
    alpha += (1.0 - alpha) * a;
  }
  if (alpha <= 0.0) discard;
  out_colour = vec4(colour, alpha);  // premultiplied
}
