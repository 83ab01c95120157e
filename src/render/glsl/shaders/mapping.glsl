// GLSL twin of core/mapping_function.cpp and mapping_table.cpp. The profile kinds
// (CS_PROFILE_C, CS_PROFILE_H), whether weight and colour lists exist (CS_HAS_WEIGHTS_C, ...)
// and the evaluation (CS_EVAL) are the variant's constants.
#ifndef CS_CONSTANT_PARAMS
uniform sampler2D lists;      // per-index weights (r) and colours (rgb), rows per Mapping.first_list_row
uniform sampler2D cycle_lut;  // row 0: 1D table of g_c; then the anti-aliasing table (x: alpha, y: level)
uniform sampler2D hatch_lut;
#endif

const float PI = 3.14159265358979;

// arccos to float precision (Abramowitz and Stegun 4.4.46: |error| <= 2e-8 before rounding).
// GLSL leaves acos's precision to the driver, and llvmpipe's is off by up to 2e-4 rad, which
// moves a 1-degree stripe's value by 1e-3 against core's.
float accurate_acos(float x) {
  float a = min(abs(x), 1.0);
  float p = -0.0012624911;
  p = p * a + 0.0066700901;
  p = p * a - 0.0170881256;
  p = p * a + 0.0308918810;
  p = p * a - 0.0501743046;
  p = p * a + 0.0889789874;
  p = p * a - 0.2145988016;
  p = p * a + 1.5707963050;
  float r = sqrt(1.0 - a) * p;
  return x < 0.0 ? PI - r : r;
}

float prototype(int kind, float width, float x) {
  if (kind == PROFILE_HAT) return max(0.0, 1.0 - abs(x) / width);
  if (kind == PROFILE_BOX) return abs(x) < width ? 1.0 : 0.0;
  if (kind == PROFILE_GAUSS) return exp(-x * x / (2.0 * width * width));
  return (x >= 0.0 && x < width) ? 1.0 - x / width : 0.0;
}

#ifdef CS_CONSTANT_PARAMS
// The lists as constant arrays (CS_WEIGHTS_C, CS_COLOURS_C, CS_WEIGHTS_H, CS_COLOURS_H, each
// of one element at least); rows 0 and 1 are g_c's, 2 and 3 g_h's, as in the list texture.
float list_weight(Mapping g, bool listed, int i) {
  if (!listed) return 1.0;
  return g.first_list_row == 0 ? CS_WEIGHTS_C[i % g.weight_count] : CS_WEIGHTS_H[i % g.weight_count];
}
vec3 list_colour(Mapping g, bool listed, int i) {
  if (!listed) return vec3(1.0);
  return g.first_list_row == 0 ? CS_COLOURS_C[i % g.colour_count] : CS_COLOURS_H[i % g.colour_count];
}
#else
float list_weight(Mapping g, bool listed, int i) {
  return !listed ? 1.0 : texelFetch(lists, ivec2(i % g.weight_count, g.first_list_row), 0).r;
}
vec3 list_colour(Mapping g, bool listed, int i) {
  return !listed ? vec3(1.0) : texelFetch(lists, ivec2(i % g.colour_count, g.first_list_row + 1), 0).rgb;
}
#endif

// x: raw sum, yzw: pattern colour (core's MappingValue), at hierarchy stride and width;
// `which`: 0 for g_c, 1 for g_h (a constant at every call: what it selects is folded).
vec4 evaluate_strided(Mapping g, int which, float alpha, int stride, float width) {
  int profile = which == 0 ? CS_PROFILE_C : CS_PROFILE_H;
  bool weights = (which == 0 ? CS_HAS_WEIGHTS_C : CS_HAS_WEIGHTS_H) == 1;
  bool colours = (which == 0 ? CS_HAS_COLOURS_C : CS_HAS_COLOURS_H) == 1;
  float spacing = g.spacing * float(stride);
  float reach = profile == PROFILE_GAUSS ? g.support * width / g.width : width;
  int last = int(g.last_index) / stride;
  int first = max(0, int(floor((alpha - reach) / spacing)));
  int stop = min(last, int(ceil((alpha + reach) / spacing)));
  float sum = 0.0;
  vec3 colour = vec3(0.0);
  for (int i = first; i <= stop; ++i) {
    float w = list_weight(g, weights, i * stride) * prototype(profile, width, alpha - float(i) * spacing);
    sum += w;
    colour += w * (list_colour(g, colours, i * stride) - g.gap_colour);
  }
  return vec4(sum, g.gap_colour + colour);
}

// The explicit non-integer level lambda (core::evaluate_at_level).
vec4 evaluate_at_level(Mapping g, int which, float alpha, float lambda) {
  lambda = clamp(lambda, 0.0, float(g.max_level));
  int l = int(floor(lambda));
  float t = lambda - float(l);
  float width = g.width * exp2(lambda);
  vec4 lo = evaluate_strided(g, which, alpha, 1 << l, width);
  if (t == 0.0) return lo;
  return mix(lo, evaluate_strided(g, which, alpha, 1 << (l + 1), width), t);
}

#ifndef CS_CONSTANT_PARAMS
// Texture lookup matching core's MappingTable lerp: texel k at alpha = k pi / (n - 1).
vec4 lookup(sampler2D table, float alpha, float lambda, int max_level) {
  ivec2 size = textureSize(table, 0);
  float x = clamp(alpha, 0.0, PI) / PI * float(size.x - 1);
  // Row 0: the 1D table; rows 1..: the 2D table, ROWS_PER_LEVEL rows per level.
  float y = lambda > 0.0 ? 1.0 + clamp(lambda, 0.0, float(max_level)) * float(ROWS_PER_LEVEL) : 0.0;
  return texture(table, (vec2(x, y) + 0.5) / vec2(size));
}

#endif

// The anti-aliasing level for an argument changing by `rate` per pixel, so that maxima stay
// `spacing_px` pixels apart (core::level_from_rate).
float level_from_rate(Mapping g, float rate, float spacing_px) {
  if (!(rate > 0.0)) return 0.0;
  return clamp(log2(rate * spacing_px / g.spacing), 0.0, float(g.max_level));
}

// With constant parameters (ParaView) the functions are always evaluated directly.
vec4 cycle_value(float alpha, float lambda) {
#ifndef CS_CONSTANT_PARAMS
  if (CS_EVAL == EVAL_LUT) return lookup(cycle_lut, alpha, lambda, P.g_c.max_level);
#endif
#if CS_AA
  if (lambda > 0.0) return evaluate_at_level(P.g_c, 0, alpha, lambda);
#endif
  return evaluate_strided(P.g_c, 0, alpha, 1, P.g_c.width);
}
vec4 hatch_value(float alpha, float lambda) {
#ifndef CS_CONSTANT_PARAMS
  if (CS_EVAL == EVAL_LUT) return lookup(hatch_lut, alpha, lambda, P.g_h.max_level);
#endif
#if CS_AA
  if (lambda > 0.0) return evaluate_at_level(P.g_h, 1, alpha, lambda);
#endif
  return evaluate_strided(P.g_h, 1, alpha, 1, P.g_h.width);
}
