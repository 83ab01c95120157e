// The speed of light (bench's floor scenario): the quad scenario's formulas written the
// simplest way, in one program with nothing chosen at run time: a full-screen triangle,
// the orthographic quad's normal field, Phong, and with FLOOR_MODE 1 or 2 the cycle (and
// hatching) sums of a Gaussian g with weights 1, white maxima and a black gap. Into an
// 8-bit target. Not a reference for images: gl_renderer.cpp's programs are.
uniform vec2 size;
uniform float aspect, tilt;  // tan of the quad's corner normals' tilt
uniform vec3 light, up;
uniform vec4 phong;          // ka, kd, ks, ns
uniform vec3 phong_colour;
uniform vec4 cycle;          // strength, lambert weight, hatch strength, 0
uniform vec4 g_c, g_h;       // spacing, width, last index, reach
layout(location = 0) out vec4 colour;

float sum(vec4 g, float alpha) {
  float s = 0.0;
  int first = max(0, int(floor((alpha - g.w) / g.x))), last = min(int(g.z), int(ceil((alpha + g.w) / g.x)));
  for (int i = first; i <= last; ++i) {
    float x = alpha - float(i) * g.x;
    s += exp(-x * x / (2.0 * g.y * g.y));
  }
  return s;
}

void main() {
  vec2 p = 2.0 * gl_FragCoord.xy / size - 1.0;
  vec3 n = normalize(vec3(p.x * tilt, p.y * tilt, 1.0));
  vec3 v = vec3(0.0, 0.0, 1.0);
  float nl = dot(n, light), d = max(0.0, nl);
  vec3 r = 2.0 * nl * n - light;
  float rv = clamp(dot(r, v), -1.0, 1.0);
  vec3 c = (phong.x + phong.y * d) * phong_colour;
  if (nl > 0.0 && rv > 0.0) c += vec3(phong.z * pow(rv, phong.w));
#if FLOOR_MODE >= 1
  float alpha = acos(rv);
  float pattern = sum(g_c, alpha);
#if FLOOR_MODE == 2
  float vu = dot(v, up);
  float denom = sqrt(max(0.0, 1.0 - rv * rv)) * sqrt(max(0.0, 1.0 - vu * vu));
  float fade = 0.0, hatch = 0.0;
  if (denom > 1e-12) {
    hatch = sum(g_h, acos(clamp((dot(r, up) - vu * rv) / denom, -1.0, 1.0)));
    float x0 = alpha, x1 = alpha - g_c.z * g_c.x;
    fade = 1.0 - clamp(exp(-x0 * x0 / (2.0 * g_c.y * g_c.y)) + exp(-x1 * x1 / (2.0 * g_c.y * g_c.y)), 0.0, 1.0);
  }
  pattern *= 1.0 + cycle.z * fade * (hatch - 1.0);
#endif
  c += cycle.x * (cycle.y * d + 1.0 - cycle.y) * vec3(pattern);
#endif
  colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
