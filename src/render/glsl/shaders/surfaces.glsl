// GLSL twins of the analytic surfaces in src/geom (sphere.cpp, torus.cpp, height_field.cpp,
// study_sphere.cpp, builtin_scenes.cpp): exact intersections and normals, no tessellation.
// The numbers come from geom::ShaderSurface (surface_params), the formulas are these.
uniform int surface_kind;  // 0 sphere, 1 torus, 2 decaying sinusoid, 3 blend, 4 study sphere, 5 isosurface
uniform vec4 surface_params[6];

bool hit_sphere(vec3 o, vec3 d, vec3 c, float r, out float t) {
  vec3 oc = o - c;
  float b = dot(oc, d), q = dot(oc, oc) - r * r, disc = b * b - q;
  if (disc < 0.0) return false;
  float s = sqrt(disc);
  t = -b - s;
  if (t <= 0.0) t = -b + s;
  return t > 0.0;
}

bool clip_box(vec3 o, vec3 d, vec3 lo, vec3 hi, out float t0, out float t1) {
  vec3 inv = 1.0 / d;
  vec3 a = (lo - o) * inv, b = (hi - o) * inv;
  vec3 near = min(a, b), far = max(a, b);
  t0 = max(max(near.x, near.y), max(near.z, 0.0));
  t1 = min(min(far.x, far.y), far.z);
  return t0 <= t1;
}

// Torus about z: params[0] = (R, r).
float torus_distance(vec3 p) { return length(vec2(length(p.xy) - surface_params[0].x, p.z)) - surface_params[0].y; }
bool hit_torus(vec3 o, vec3 d, out float t, out vec3 n) {
  float R = surface_params[0].x, r = surface_params[0].y;
  float t1;
  if (!clip_box(o, d, vec3(-R - r, -R - r, -r), vec3(R + r, R + r, r), t, t1)) return false;
  for (int i = 0; i < 512 && t <= t1; ++i) {
    float dist = torus_distance(o + t * d);
    if (abs(dist) < 1e-6 * (1.0 + t)) {
      vec3 p = o + t * d;
      float rho = length(p.xy);
      n = normalize(p - vec3(p.xy / rho * R, 0.0));
      return true;
    }
    t += abs(dist);
  }
  return false;
}

// Heights with gradient: x z, y dz/dx, z dz/dy.
vec3 decaying_sinusoid(vec2 q) {  // params[1] = (a, omega, sigma)
  float a = surface_params[1].x, w = surface_params[1].y, s = surface_params[1].z;
  float e = exp(-dot(q, q) / (2.0 * s * s));
  float h = a * sin(w * q.x) * sin(w * q.y) * e;
  return vec3(h, a * e * w * cos(w * q.x) * sin(w * q.y) - h * q.x / (s * s),
              a * e * w * sin(w * q.x) * cos(w * q.y) - h * q.y / (s * s));
}
vec3 smoothstep5(float t) {  // value, first and second derivative
  if (t <= 0.0) return vec3(0.0);
  if (t >= 1.0) return vec3(1.0, 0.0, 0.0);
  return vec3(t * t * t * (t * (6.0 * t - 15.0) + 10.0), 30.0 * t * t * (t - 1.0) * (t - 1.0),
              60.0 * t * (2.0 * t - 1.0) * (t - 1.0));
}
vec2 blend_g1(float x, float rise, float hw) {  // z, dz
  float w = 2.0 * hw, theta = 2.0 * atan(rise / w), rho = 0.5 * w / sin(theta);
  if (x <= -hw) return vec2(0.0);
  if (x >= hw) return vec2(rise, 0.0);
  if (x <= 0.0) { float u = x + hw, root = sqrt(rho * rho - u * u); return vec2(rho - root, u / root); }
  float u = x - hw, root = sqrt(rho * rho - u * u);
  return vec2(rise - rho + root, -u / root);
}
vec3 blend_height(vec2 q) {  // params[1] = (rise, half width, seam)
  float rise = surface_params[1].x, hw = surface_params[1].y, seam = surface_params[1].z;
  vec2 g1 = blend_g1(q.x, rise, hw);
  vec3 s2 = smoothstep5((q.x + hw) / (2.0 * hw));
  vec2 g2 = vec2(rise * s2.x, rise * s2.y / (2.0 * hw));
  vec3 s = smoothstep5((q.y + seam) / (2.0 * seam));
  return vec3(mix(g1.x, g2.x, s.x), mix(g1.y, g2.y, s.x), s.y / (2.0 * seam) * (g2.x - g1.x));
}
vec3 height(vec2 q) { return surface_kind == 2 ? decaying_sinusoid(q) : blend_height(q); }

// params[2] = box lo, params[3] = box hi, params[2].w = slope bound.
bool hit_height_field(vec3 o, vec3 d, out float t, out vec3 n) {
  float t1;
  if (!clip_box(o, d, surface_params[2].xyz, surface_params[3].xyz, t, t1)) return false;
  float lipschitz = abs(d.z) + surface_params[2].w * length(d.xy);
  for (int i = 0; i < 4000 && t <= t1; ++i) {
    vec3 p = o + t * d;
    vec3 s = height(p.xy);
    float value = p.z - s.x;
    if (abs(value) < 2e-6) {
      for (int k = 0; k < 2; ++k) {  // Newton polish
        float slope = d.z - (s.y * d.x + s.z * d.y);
        if (abs(slope) > 1e-9) t -= value / slope;
        p = o + t * d;
        s = height(p.xy);
        value = p.z - s.x;
      }
      if (any(lessThan(p.xy, surface_params[2].xy)) || any(greaterThan(p.xy, surface_params[3].xy))) return false;
      n = normalize(vec3(-s.y, -s.z, 1.0));
      return true;
    }
    t += abs(value) / lipschitz;
  }
  return false;
}

// Study sphere: params[1] = patch centre, params[2] = e1, params[3] = e2 (unit),
// params[4] = (type 0 line / 1 triangle, length, line width, side), params[5].x = tilt.
vec3 study_normal(vec3 p) {
  vec3 c = surface_params[1].xyz, e1 = surface_params[2].xyz, e2 = surface_params[3].xyz;
  if (dot(p, c) <= 0.0) return p;
  float u = atan(dot(p, e1), dot(p, c)), v = atan(dot(p, e2), dot(p, c));
  bool inside;
  if (surface_params[4].x < 0.5) {
    inside = abs(u) < 0.5 * surface_params[4].y && abs(v) < 0.5 * surface_params[4].z;
  } else {
    float s = surface_params[4].w, h = s * sqrt(3.0) / 2.0, top = 2.0 * h / 3.0, bottom = -h / 3.0;
    inside = v >= bottom && v <= top && abs(u) < 0.5 * s * (top - v) / h;
  }
  if (!inside) return p;
  float ct = cos(surface_params[5].x), st = sin(surface_params[5].x);
  return normalize(ct * p + st * cross(e1, p) + (1.0 - ct) * dot(e1, p) * e1);
}

// Second derivatives (zxx, zxy, zyy) of the height fields, as builtin_scenes.cpp's.
vec3 decaying_sinusoid_hessian(vec2 q) {
  float a = surface_params[1].x, w = surface_params[1].y, s = surface_params[1].z;
  float s2 = s * s, e = exp(-dot(q, q) / (2.0 * s2));
  float sx = sin(w * q.x), sy = sin(w * q.y), cx = cos(w * q.x), cy = cos(w * q.y);
  float ex = -q.x / s2, ey = -q.y / s2;
  float exx = q.x * q.x / (s2 * s2) - 1.0 / s2, eyy = q.y * q.y / (s2 * s2) - 1.0 / s2, exy = q.x * q.y / (s2 * s2);
  return a * e * vec3(-w * w * sx * sy + 2.0 * w * cx * sy * ex + sx * sy * exx,
                      w * w * cx * cy + w * cx * sy * ey + w * sx * cy * ex + sx * sy * exy,
                      -w * w * sx * sy + 2.0 * w * sx * cy * ey + sx * sy * eyy);
}
float blend_g1_second(float x, float rise, float hw) {
  float w = 2.0 * hw, theta = 2.0 * atan(rise / w), rho = 0.5 * w / sin(theta);
  if (x <= -hw || x >= hw) return 0.0;
  float u = x <= 0.0 ? x + hw : x - hw, root = sqrt(rho * rho - u * u);
  return (x <= 0.0 ? 1.0 : -1.0) * rho * rho / (root * root * root);
}
vec3 blend_hessian(vec2 q) {
  float rise = surface_params[1].x, hw = surface_params[1].y, seam = surface_params[1].z;
  vec2 g1 = blend_g1(q.x, rise, hw);
  float g1xx = blend_g1_second(q.x, rise, hw);
  vec3 s2 = smoothstep5((q.x + hw) / (2.0 * hw));
  vec3 g2 = vec3(rise * s2.x, rise * s2.y / (2.0 * hw), rise * s2.z / (4.0 * hw * hw));
  vec3 s = smoothstep5((q.y + seam) / (2.0 * seam));
  return vec3(mix(g1xx, g2.z, s.x), s.y / (2.0 * seam) * (g2.y - g1.y), s.z / (4.0 * seam * seam) * (g2.x - g1.x));
}

// The principal curvatures at point p of the scene's surface with outward normal n (twin
// of geom's AnalyticSurface::curvature); false where it has none (the study sphere's
// imperfection is a normal field, not a shape; isosurfaces: not yet).
bool surface_curvature(vec3 p, vec3 n, out vec2 k, out vec3 d1) {
  k = vec2(0.0);
  d1 = vec3(0.0);
  if (surface_kind == 0) {
    k = vec2(1.0 / surface_params[0].w);
    d1 = normalize(cross(abs(n.z) < 0.9 ? vec3(0, 0, 1) : vec3(1, 0, 0), n));
    return true;
  }
  if (surface_kind == 1) {
    float R = surface_params[0].x, r = surface_params[0].y, rho = length(p.xy);
    if (!(rho > 0.0)) return false;
    vec3 along_ring = vec3(-p.y, p.x, 0.0) / rho;
    float cos_v = dot(n.xy, p.xy) / rho;
    k = vec2(1.0 / r, cos_v / (R + r * cos_v));
    d1 = cross(n, along_ring);
    return true;
  }
  if (surface_kind == 2 || surface_kind == 3) {
    vec3 s = height(p.xy);
    vec3 h = surface_kind == 2 ? decaying_sinusoid_hessian(p.xy) : blend_hessian(p.xy);
    return curvature_from_derivatives(vec3(1, 0, s.y), vec3(0, 1, s.z), vec3(0, 0, h.x), vec3(0, 0, h.y),
                                      vec3(0, 0, h.z), n, k, d1);
  }
  return false;
}

// The nearest hit of the scene's surface: t and the analytic normal.
bool hit_iso_volume(vec3 o, vec3 d, out float t, out vec3 n);  // iso_volume.glsl

bool hit_surface(vec3 o, vec3 d, out float t, out vec3 n) {
  if (surface_kind == 5) return hit_iso_volume(o, d, t, n);
  if (surface_kind == 0 || surface_kind == 4) {
    if (!hit_sphere(o, d, surface_params[0].xyz, surface_params[0].w, t)) return false;
    vec3 p = normalize(o + t * d - surface_params[0].xyz);
    n = surface_kind == 4 ? study_normal(p) : p;
    return true;
  }
  if (surface_kind == 1) return hit_torus(o, d, t, n);
  return hit_height_field(o, d, t, n);
}
