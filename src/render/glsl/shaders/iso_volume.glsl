// The GLSL twin of geom::IsoSurface (iso_surface.cpp) on volume_sampling.glsl.
// surface_params[0..2]: rows of world_to_index; [3]: dims, iso; [4].x: step in voxels.

vec3 to_index(vec3 p, float w) {
  return vec3(dot(surface_params[0], vec4(p, w)), dot(surface_params[1], vec4(p, w)), dot(surface_params[2], vec4(p, w)));
}

bool hit_iso_volume(vec3 wo, vec3 wd, out float t, out vec3 n) {
  ivec3 dims = ivec3(surface_params[3].xyz);
  float iso = surface_params[3].w;
  vec3 o = to_index(wo, 1.0), d = to_index(wd, 0.0);
  float lo = 0.0, hi = 1e30;
  if (!volume_clip(o, d, dims, lo, hi)) return false;
  float span = hi - lo;
  lo += 1e-6 * span;
  hi -= 1e-6 * span;
  float dt = surface_params[4].x / length(d);
  float t_prev = lo;
  bool have_prev = volume_inside(o + lo * d, dims);
  float f_prev = have_prev ? volume_value(o + lo * d, dims) - iso : 0.0;
  for (int i = 0; i < 20000 && t_prev < hi; ++i) {
    // Bricks without the surface are skipped along the same lattice as on the cpu.
    if (!brick_matters(o + t_prev * d)) {
      float e = brick_exit(o, d, t_prev);
      if (e >= hi) return false;
      float last = lo + floor((e - lo) / dt - 1e-3) * dt;
      if (last > t_prev + 0.5 * dt) {
        t_prev = last;
        have_prev = volume_inside(o + t_prev * d, dims);
        f_prev = have_prev ? volume_value(o + t_prev * d, dims) - iso : 0.0;
        continue;
      }
    }
    float tc = min(t_prev + dt, hi);
    vec3 g = o + tc * d;
    bool inside = volume_inside(g, dims);
    float fc = inside ? volume_value(g, dims) - iso : 0.0;
    if (have_prev && inside && ((f_prev <= 0.0) != (fc <= 0.0))) {
      float a = t_prev, b = tc, fa = f_prev;
      for (int k = 0; k < 40 && (b - a) * length(d) > 1e-4; ++k) {
        float mid = 0.5 * (a + b);
        float fm = volume_value(o + mid * d, dims) - iso;
        if ((fa <= 0.0) == (fm <= 0.0)) { a = mid; fa = fm; } else { b = mid; }
      }
      t = 0.5 * (a + b);
      vec3 gw = volume_world_gradient(volume_index_gradient(o + t * d, dims), surface_params[0], surface_params[1],
                                      surface_params[2]);
      n = length(gw) > 0.0 ? normalize(gw) : -wd;
      return true;
    }
    f_prev = fc;
    have_prev = inside;
    t_prev = tc;
  }
  return false;
}
