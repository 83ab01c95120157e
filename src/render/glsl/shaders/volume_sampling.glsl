// A volume's samples on the GPU, the GLSL twin of geom::ScalarVolume (scalar_volume.cpp).
// The samples come as floats (R32F) or as integer codes (R8/R16 normalised: value = scale *
// code + offset, geom::integer_coding); stored gradients (Sobel or central,
// geom::GradientFilter) as RGB32F index-space gradients. Two ways to interpolate:
// - volume_value, volume_index_gradient: texels read by texelFetch and interpolated here,
//   in float on every driver, as the cpu does (isosurfaces, whose bisection and normals
//   need it);
// - volume_filtered_value_gradient: the texture units' trilinear filtering, one read a
//   value (DVR, which reads seven values at every sample: 4x faster on llvmpipe). Its
//   weights are float on llvmpipe, but 8-bit fixed point on NVIDIA GPUs (an error of at most
//   1/512 of the change across a voxel), below DVR's own sampling error.
uniform sampler3D volume_samples;    // unit 3, linear filtering
uniform sampler3D volume_gradients;  // unit 5, linear filtering
uniform vec4 volume_coding;          // x: scale, y: offset of the texel values; w: 1 stored gradients
uniform usampler3D volume_bricks;    // unit 8: geom::BrickMask's marks, one texel a brick of 8^3 cells

// Whether the brick holding index point g matters to the ray (geom::BrickMask::matters).
bool brick_matters(vec3 g) {
  ivec3 n = textureSize(volume_bricks, 0);
  return texelFetch(volume_bricks, clamp(ivec3(floor(g / 8.0)), ivec3(0), n - 1), 0).r != 0u;
}

// Where the ray o + t d leaves the brick holding o + t d (geom::BrickMask::exit).
float brick_exit(vec3 o, vec3 d, float t) {
  ivec3 b = clamp(ivec3(floor((o + t * d) / 8.0)), ivec3(0), textureSize(volume_bricks, 0) - 1);
  float out_t = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (abs(d[a]) < 1e-30) continue;
    float face = float(d[a] > 0.0 ? b[a] + 1 : b[a]) * 8.0;
    out_t = min(out_t, (face - o[a]) / d[a]);
  }
  return out_t;
}

float volume_texel(ivec3 c, ivec3 n) {
  return texelFetch(volume_samples, clamp(c, ivec3(0), n - 1), 0).r * volume_coding.x + volume_coding.y;
}

bool volume_inside(vec3 g, ivec3 n) { return all(greaterThanEqual(g, vec3(0.0))) && all(lessThanEqual(g, vec3(n - 1))); }

// Trilinear at index point g (inside the grid).
float volume_value(vec3 g, ivec3 n) {
  ivec3 c = min(ivec3(g), n - 2);
  vec3 f = g - vec3(c);
  float v = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    vec3 w3 = mix(vec3(1.0) - f, f, vec3(o));
    v += w3.x * w3.y * w3.z * volume_texel(c + o, n);
  }
  return v;
}

// The index-space gradient at g (inside the grid): the stored one interpolated, or central
// differences of the trilinear field half a voxel either way.
vec3 volume_index_gradient(vec3 g, ivec3 n) {
  vec3 hi_corner = vec3(n - 1);
  vec3 gi;
  if (volume_coding.w > 0.5) {
    vec3 p = clamp(g, vec3(0.0), hi_corner);
    ivec3 c = min(ivec3(p), n - 2);
    vec3 f = p - vec3(c);
    gi = vec3(0.0);
    for (int corner = 0; corner < 8; ++corner) {
      ivec3 o = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      vec3 w3 = mix(vec3(1.0) - f, f, vec3(o));
      gi += w3.x * w3.y * w3.z * texelFetch(volume_gradients, c + o, 0).xyz;
    }
    return gi;
  }
  for (int ax = 0; ax < 3; ++ax) {
    vec3 l = g, h = g;
    l[ax] = max(0.0, g[ax] - 0.5);
    h[ax] = min(hi_corner[ax], g[ax] + 0.5);
    gi[ax] = h[ax] > l[ax] ? (volume_value(h, n) - volume_value(l, n)) / (h[ax] - l[ax]) : 0.0;
  }
  return gi;
}

// The trilinear value at g (inside the grid) by the texture unit.
float volume_filtered(vec3 g, ivec3 n) { return texture(volume_samples, (g + 0.5) / vec3(n)).r * volume_coding.x + volume_coding.y; }

// The value and index-space gradient at g (inside the grid) by the texture units: the same
// definitions as volume_value and volume_index_gradient (the gradient's points clamped to
// the grid, as the cpu does at its borders).
float volume_filtered_value_gradient(vec3 g, ivec3 n, out vec3 gi) {
  vec3 hi_corner = vec3(n - 1);
  if (volume_coding.w > 0.5) {
    gi = texture(volume_gradients, (clamp(g, vec3(0.0), hi_corner) + 0.5) / vec3(n)).xyz;
  } else {
    for (int ax = 0; ax < 3; ++ax) {
      vec3 l = g, h = g;
      l[ax] = max(0.0, g[ax] - 0.5);
      h[ax] = min(hi_corner[ax], g[ax] + 0.5);
      gi[ax] = h[ax] > l[ax] ? (volume_filtered(h, n) - volume_filtered(l, n)) / (h[ax] - l[ax]) : 0.0;
    }
  }
  return volume_filtered(g, n);
}

// The world-space gradient from the index-space one: M^T with M's rows r0, r1, r2
// (world_to_index), as ScalarVolume's inverse transpose.
vec3 volume_world_gradient(vec3 gi, vec4 r0, vec4 r1, vec4 r2) { return gi.x * r0.xyz + gi.y * r1.xyz + gi.z * r2.xyz; }

// The ray o + t d (index space) clipped to the grid's box: false if it misses.
bool volume_clip(vec3 o, vec3 d, ivec3 n, inout float lo, inout float hi) {
  vec3 hi_corner = vec3(n - 1);
  for (int a = 0; a < 3; ++a) {
    if (abs(d[a]) < 1e-30) {
      if (o[a] < 0.0 || o[a] > hi_corner[a]) return false;
      continue;
    }
    float t0 = (0.0 - o[a]) / d[a], t1 = (hi_corner[a] - o[a]) / d[a];
    lo = max(lo, min(t0, t1));
    hi = min(hi, max(t0, t1));
  }
  return lo < hi;
}
