// The GLSL twin of geom::IsoSurface (iso_surface.cpp): the volume's samples in a 3D texture
// (R32F, one texel a sample), read by texelFetch and interpolated here as scalar_volume.cpp
// does (no filtering hardware: its weights are not float on every driver).
// surface_params[0..2]: rows of world_to_index; [3]: dims, iso; [4].x: step in voxels.
uniform sampler3D volume_samples;

float iso_sample(ivec3 c) { return texelFetch(volume_samples, clamp(c, ivec3(0), ivec3(surface_params[3].xyz) - 1), 0).r; }

// Trilinear at index point g (inside the grid), minus the iso value.
float iso_value(vec3 g) {
  ivec3 n = ivec3(surface_params[3].xyz);
  ivec3 c = min(ivec3(g), n - 2);
  vec3 f = g - vec3(c);
  float v = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    vec3 w3 = mix(vec3(1.0) - f, f, vec3(o));
    v += w3.x * w3.y * w3.z * iso_sample(c + o);
  }
  return v - surface_params[3].w;
}

bool iso_inside(vec3 g) { return all(greaterThanEqual(g, vec3(0.0))) && all(lessThanEqual(g, surface_params[3].xyz - 1.0)); }

vec3 to_index(vec3 p, float w) {
  return vec3(dot(surface_params[0], vec4(p, w)), dot(surface_params[1], vec4(p, w)), dot(surface_params[2], vec4(p, w)));
}

bool hit_iso_volume(vec3 wo, vec3 wd, out float t, out vec3 n) {
  vec3 o = to_index(wo, 1.0), d = to_index(wd, 0.0);
  vec3 hi_corner = surface_params[3].xyz - 1.0;
  float lo = 0.0, hi = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (abs(d[a]) < 1e-30) {
      if (o[a] < 0.0 || o[a] > hi_corner[a]) return false;
      continue;
    }
    float t0 = (0.0 - o[a]) / d[a], t1 = (hi_corner[a] - o[a]) / d[a];
    lo = max(lo, min(t0, t1));
    hi = min(hi, max(t0, t1));
  }
  if (!(lo < hi)) return false;
  float span = hi - lo;
  lo += 1e-6 * span;
  hi -= 1e-6 * span;
  float dt = surface_params[4].x / length(d);
  float t_prev = lo;
  float f_prev = iso_inside(o + lo * d) ? iso_value(o + lo * d) : 0.0;
  bool have_prev = iso_inside(o + lo * d);
  for (int i = 0; i < 20000 && t_prev < hi; ++i) {
    float tc = min(t_prev + dt, hi);
    vec3 g = o + tc * d;
    bool inside = iso_inside(g);
    float fc = inside ? iso_value(g) : 0.0;
    if (have_prev && inside && ((f_prev <= 0.0) != (fc <= 0.0))) {
      float a = t_prev, b = tc, fa = f_prev;
      for (int k = 0; k < 40 && (b - a) * length(d) > 1e-4; ++k) {
        float mid = 0.5 * (a + b);
        float fm = iso_value(o + mid * d);
        if ((fa <= 0.0) == (fm <= 0.0)) { a = mid; fa = fm; } else { b = mid; }
      }
      t = 0.5 * (a + b);
      // The gradient as scalar_volume.cpp: half a voxel either way, then M^T.
      vec3 p = o + t * d, gi;
      for (int ax = 0; ax < 3; ++ax) {
        vec3 l = p, h = p;
        l[ax] = max(0.0, p[ax] - 0.5);
        h[ax] = min(hi_corner[ax], p[ax] + 0.5);
        gi[ax] = h[ax] > l[ax] ? (iso_value(h) - iso_value(l)) / (h[ax] - l[ax]) : 0.0;
      }
      vec3 gw = gi.x * surface_params[0].xyz + gi.y * surface_params[1].xyz + gi.z * surface_params[2].xyz;
      n = length(gw) > 0.0 ? normalize(gw) : -wd;
      return true;
    }
    f_prev = fc;
    have_prev = inside;
    t_prev = tc;
  }
  return false;
}
