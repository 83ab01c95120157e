// GLSL twin of core/curvature.cpp: principal curvatures from a parametrisation's
// derivatives or from an interpolated curvature tensor, signed positive where the surface
// bends away from its outward normal. Used where CS_ANALYSIS is 1.

// A unit vector normal to the unit vector n (core's any_tangent).
vec3 any_tangent(vec3 n) {
  vec3 axis = abs(n.x) < 0.6 ? vec3(1, 0, 0) : (abs(n.y) < 0.6 ? vec3(0, 1, 0) : vec3(0, 0, 1));
  return normalize(cross(n, axis));
}

// k1 >= k2 and the direction of k1; false where the tangents are degenerate.
bool curvature_from_derivatives(vec3 su, vec3 sv, vec3 suu, vec3 suv, vec3 svv, vec3 outward, out vec2 k,
                                out vec3 d1) {
  float e = dot(su, su), f = dot(su, sv), g = dot(sv, sv);
  float det = e * g - f * f;
  if (!(det > 1e-12 * e * g)) return false;
  float l = -dot(suu, outward), m = -dot(suv, outward), nn = -dot(svv, outward);
  float a = (g * l - f * m) / det, b = (g * m - f * nn) / det;
  float c = (e * m - f * l) / det, d = (e * nn - f * m) / det;
  float mean = 0.5 * (a + d), root = sqrt(max(0.25 * (a - d) * (a - d) + b * c, 0.0));
  k = vec2(mean + root, mean - root);
  float x0 = b, y0 = k.x - a, x1 = k.x - d, y1 = c;
  float n0 = x0 * x0 + y0 * y0, n1 = x1 * x1 + y1 * y1;
  float scale = abs(k.x) + abs(k.y);
  vec3 dir = n0 >= n1 ? x0 * su + y0 * sv : x1 * su + y1 * sv;
  if (!(max(n0, n1) > 1e-12 * scale * scale) || !(length(dir) > 0.0)) dir = su;
  vec3 un = normalize(outward);
  d1 = normalize(dir - dot(dir, un) * un);
  return true;
}

// The tensor (diagonal xx, yy, zz; off-diagonal xy, xz, yz) on the plane normal to n.
void curvature_from_tensor(vec3 diag, vec3 off, vec3 n, out vec2 k, out vec3 d1) {
  mat3 t = mat3(diag.x, off.x, off.y, off.x, diag.y, off.z, off.y, off.z, diag.z);
  vec3 e1 = any_tangent(n), e2 = cross(n, e1);
  float a = dot(e1, t * e1), b = dot(e1, t * e2), d = dot(e2, t * e2);
  float mean = 0.5 * (a + d), root = length(vec2(0.5 * (a - d), b));
  // atan(0, 0) is undefined in GLSL (an umbilic, a plane): 0 there, as C++'s atan2 gives.
  float theta = abs(b) + abs(a - d) > 0.0 ? 0.5 * atan(2.0 * b, a - d) : 0.0;
  k = vec2(mean + root, mean - root);
  d1 = cos(theta) * e1 + sin(theta) * e2;
}

// The analysis channels (outputs.glsl's out_analysis): k1, k2, the sine of the draft angle
// against `pull` (N.pull: the renderer takes its asin in double, as GLSL's asin in float
// loses 1e-4), and the map's light 0.55 + 0.45 max(0, N.L) (core::analysis_shade),
// negative where the surface has no curvature; d1 goes to out_depth.yzw.
uniform vec3 pull;
void write_analysis(vec3 outward, vec3 dir, bool has_curvature, vec2 k, vec3 d1) {
#if CS_ANALYSIS
  vec3 n = facing(outward, dir);
  float shade = 0.55 + 0.45 * max(0.0, dot(n, F.light));
  float draft = clamp(dot(normalize(outward), pull), -1.0, 1.0);
  out_analysis = has_curvature ? vec4(k, draft, shade) : vec4(0.0, 0.0, draft, -shade);
  out_depth.yzw = has_curvature ? d1 : vec3(0.0);
#endif
}
