// GLSL twin of core/shading_model.cpp, hatching.cpp and illumination.cpp.
// Compiled per variant (glsl/shader_variant.h: CS_PATTERN, CS_BASE, CS_HIGHLIGHTS,
// CS_SILHOUETTES, CS_ARCCOS, CS_HATCH_COMBINE, ...): every test on them is a constant, so
// what a variant does not use is not in its program. CS_PATTERN is core::Pattern (0 none,
// 1 cycle, 2 hatched, 3 zebra, 4 isophotes, 5 highlight lines); with CS_AOVS 0 the terms
// nobody reads are not evaluated.
#define CS_NEEDS_CYCLE (CS_PATTERN != 0 || CS_AOVS)
#define CS_NEEDS_HATCH (CS_PATTERN == 2 || CS_AOVS)
struct Terms {
  vec3 colour;
  float s_c, s_h, fade, alpha, n_dot_l;
};

float pattern_argument(float cosine, bool use_arccos) {
  float d = clamp(cosine, -1.0, 1.0);
  return use_arccos ? accurate_acos(d) : (1.0 - d) * PI / 2.0;
}

// The cosine of a unit vector's angle about the tube axis (core::tube_angle_cosine); 1
// where it is undefined, as core's.
float tube_angle_cosine(vec3 r, vec3 v, vec3 u) {
  vec3 across = cross(u, v);
  float across_length = length(across);
  if (!(across_length > 1e-12)) return 1.0;
  vec3 right = across / across_length;
  bool vertical = P.zebra_vertical == 1;
  vec3 axis = vertical ? u : right, from = vertical ? right : u;
  float along = dot(r, axis);
  float rest = length(r - along * axis);
  if (!(rest > 1e-12)) return 1.0;
  return clamp(dot(r, from) / rest, -1.0, 1.0);
}

// Reflection lines (core::reflection_line_cosine): the reflected view ray's tube angle.
float reflection_line_cosine(vec3 n, vec3 v, vec3 u) { return tube_angle_cosine(2.0 * dot(n, v) * n - v, v, u); }

// The arguments of g_c and g_h (core::ShadingModel::arguments); w: 1 where the hatch is defined.
vec4 pattern_arguments(vec3 n, vec3 l, vec3 v, vec3 u) {
  vec3 r = 2.0 * dot(n, l) * n - l;
  float rv = clamp(dot(r, v), -1.0, 1.0);
  const bool use_arccos = CS_ARCCOS == 1;
#if CS_PATTERN == 3
  return vec4(rv, pattern_argument(reflection_line_cosine(n, v, u), use_arccos), 0.0, 0.0);
#elif CS_PATTERN == 4
  return vec4(rv, pattern_argument(dot(n, l), use_arccos), 0.0, 0.0);  // isophotes
#elif CS_PATTERN == 5
  return vec4(rv, pattern_argument(tube_angle_cosine(n, v, u), use_arccos), 0.0, 0.0);  // highlight lines
#endif
  float hatch = 0.0, defined = 0.0;
#if CS_NEEDS_HATCH
  float vu = dot(v, u);
  float denom = sqrt(max(0.0, 1.0 - rv * rv)) * sqrt(max(0.0, 1.0 - vu * vu));
  if (denom > 1e-12) {
    hatch = pattern_argument(clamp((dot(r, u) - vu * rv) / denom, -1.0, 1.0), use_arccos);
    defined = 1.0;
  }
#endif
  return vec4(rv, pattern_argument(rv, use_arccos), hatch, defined);
}

// Curves (core::ShadingModel::curve_arguments): R.V from Eq. 7, the hatch from Eq. 8.
vec4 curve_pattern_arguments(vec3 t, vec3 l, vec3 v, vec3 u) {
  float lt = clamp(dot(l, t), -1.0, 1.0), vt = clamp(dot(v, t), -1.0, 1.0);
  float rv = clamp(sqrt(max(0.0, 1.0 - lt * lt)) * sqrt(max(0.0, 1.0 - vt * vt)) - lt * vt, -1.0, 1.0);
  const bool use_arccos = CS_ARCCOS == 1;
#if CS_PATTERN == 3 || CS_PATTERN == 5
  // The normal in the plane of V and T (core::curve_reflection_line_cosine, curve_normal_tube_cosine).
  vec3 nv = v - dot(v, t) * t;
#if CS_PATTERN == 3
  float z = length(nv) > 1e-12 ? reflection_line_cosine(nv / length(nv), v, u) : 1.0;
#else
  float z = length(nv) > 1e-12 ? tube_angle_cosine(nv / length(nv), v, u) : 1.0;
#endif
  return vec4(rv, pattern_argument(z, use_arccos), 0.0, 0.0);
#elif CS_PATTERN == 4
  return vec4(rv, pattern_argument(sqrt(1.0 - lt * lt), use_arccos), 0.0, 0.0);  // isophotes
#endif
  float hatch = 0.0, defined = 0.0;
#if CS_NEEDS_HATCH
  vec3 a = cross(v, t), b = cross(v, u);
  float la = length(a), lb = length(b);
  if (la > 1e-12 && lb > 1e-12) {
    hatch = pattern_argument(abs(dot(a, b)) / (la * lb), use_arccos);
    defined = 1.0;
  }
#endif
  return vec4(rv, pattern_argument(rv, use_arccos), hatch, defined);
}

// The terms from the pattern arguments `a` and the diffuse cosine (surfaces and curves).
Terms shade_terms(vec4 a, float diffuse_cosine, vec2 levels, vec3 tint) {
  Terms t;
  t.n_dot_l = diffuse_cosine;
  float rv = a.x;
  // alpha is arccos(R.V) in every mode (core's); with arccos on, Phong's, cycle's and the
  // hatched pattern's cycle argument is that already.
#if CS_PATTERN <= 2
  t.alpha = CS_ARCCOS == 1 ? a.y : accurate_acos(rv);
#else
  t.alpha = accurate_acos(rv);
#endif
#if CS_NEEDS_CYCLE
  vec4 c = cycle_value(a.y, levels.x);
#else
  vec4 c = vec4(0.0);
#endif
#if CS_NEEDS_HATCH
  vec4 h = hatch_value(a.z, levels.y);
#else
  vec4 h = vec4(0.0);
#endif
  t.s_c = c.x;
  t.s_h = h.x;
  t.fade = 0.0;
#if CS_NEEDS_HATCH
  float ends = prototype(CS_PROFILE_C, P.g_c.width, a.y) +
               prototype(CS_PROFILE_C, P.g_c.width, a.y - P.g_c.last_index * P.g_c.spacing);
  if (a.w > 0.5) t.fade = 1.0 - clamp(ends, 0.0, 1.0);
#endif

  float d = max(0.0, t.n_dot_l);
  vec3 colour = vec3(0.0);
  if (CS_BASE == BASE_PHONG) colour += (P.ka + P.kd * d) * P.phong_colour * tint;
  if (CS_BASE == BASE_COOL_WARM) {
    vec3 k_cool = P.cool + P.cool_warm_a * P.object * tint;
    vec3 k_warm = P.warm + P.cool_warm_b * P.object * tint;
    float s = 0.5 * (1.0 + clamp(t.n_dot_l, -1.0, 1.0));
    colour += s * k_warm + (1.0 - s) * k_cool;
  }
  if (CS_HIGHLIGHTS == 1 && t.n_dot_l > 0.0 && rv > 0.0) colour += vec3(P.ks * pow(rv, P.ns));
#if CS_PATTERN != 0
  {
    vec3 pattern = c.yzw;
    if (CS_PATTERN == PATTERN_HATCHED) {  // hatched
      float k = P.hatch_strength * t.fade;
      pattern = CS_HATCH_COMBINE == HATCH_COMBINE_MODULATE ? c.yzw * (vec3(1.0) + k * (h.yzw - vec3(1.0))) : c.yzw + k * (h.yzw - P.g_h.gap_colour);
    }
    float w = P.lambert_weight * d + (1.0 - P.lambert_weight);
    colour += P.cycle_strength * w * pattern;
  }
#endif
  t.colour = clamp(colour, 0.0, 1.0);
  return t;
}

// `tint` multiplies the base colour (volume samples coloured by a transfer function), as
// core's shade with a tint.
Terms shade_tinted(vec3 n, vec3 l, vec3 v, vec3 u, vec2 levels, vec3 tint) {
  Terms t = shade_terms(pattern_arguments(n, l, v, u), dot(n, l), levels, tint);
  if (CS_SILHOUETTES == 1 && dot(n, v) < P.silhouette_threshold) t.colour = P.silhouette_colour;
  return t;
}

Terms shade(vec3 n, vec3 l, vec3 v, vec3 u, vec2 levels) { return shade_tinted(n, l, v, u, levels, vec3(1.0)); }

// The illuminated lines' diffuse term sqrt(1 - (L.T)^2) in place of N.L; no silhouettes.
// `tint` multiplies the base colour (curves coloured by a scalar), as core's shade_curve.
Terms shade_curve(vec3 t, vec3 l, vec3 v, vec3 u, vec2 levels, vec3 tint) {
  float lt = clamp(dot(l, t), -1.0, 1.0);
  return shade_terms(curve_pattern_arguments(t, l, v, u), sqrt(1.0 - lt * lt), levels, tint);
}
