flat in vec3 end_a, end_b, tangent_a, tangent_b, tint_a, tint_b;
flat in vec2 pixel_a, pixel_b;
uniform float half_width;
uniform float halo_width, halo_gap;
uniform vec3 halo_colour;
uniform int halo_pass;  // 1: the halos (colour and depth only), before the curves
uniform float depth_bias;  // pixels towards the viewer (curves on surfaces)
uniform mat4 view_projection;

// Window depth of `point` moved `extra` further along the view direction.
float window_depth(vec3 point, float depth, float extra) {
  vec3 moved = F.eye + (CS_ORTHOGRAPHIC == 1 ? point - F.eye + extra * -F.back
                                                  : (point - F.eye) * ((depth + extra) / depth));
  vec4 clip = view_projection * vec4(moved, 1.0);
  return 0.5 * clip.z / clip.w + 0.5;
}

// Anti-aliasing levels of the segment, as cpu/curve_pass.cpp's segment_levels: the rate of
// the pattern arguments per pixel along its image, from their values at the two ends.
vec2 segment_levels() {
#if !CS_AA
  return vec2(0.0);
#else
  vec3 da = CS_ORTHOGRAPHIC == 1 ? -F.back : normalize(end_a - F.eye);
  vec3 db = CS_ORTHOGRAPHIC == 1 ? -F.back : normalize(end_b - F.eye);
  vec4 pa = curve_pattern_arguments(tangent_a, F.light, pattern_view(end_a, da), F.pattern_up);
  vec4 pb = curve_pattern_arguments(tangent_b, F.light, pattern_view(end_b, db), F.pattern_up);
  float pixels = max(length(pixel_b - pixel_a), 1e-6);
  float hatch = pa.w > 0.5 && pb.w > 0.5 ? level_from_rate(P.g_h, abs(pb.z - pa.z) / pixels, F.aa_spacing_px) : 0.0;
  return vec2(level_from_rate(P.g_c, abs(pb.y - pa.y) / pixels, F.aa_spacing_px), hatch);
#endif
}

void main() {
  // The point of the segment's image nearest this pixel, as cpu/curve_pass.cpp.
  vec2 d = pixel_b - pixel_a, p = gl_FragCoord.xy - pixel_a;
  float len2 = dot(d, d);
  float u = len2 > 0.0 ? clamp(dot(p, d) / len2, 0.0, 1.0) : 0.0;
  float offset = length(p - u * d);
  vec3 point = mix(end_a, end_b, u);
  // Depth linear along the segment's image (as the cpu pass).
  float depth_a = dot(end_a - F.eye, -F.back), depth_b = dot(end_b - F.eye, -F.back);
  float depth = mix(depth_a, depth_b, u);
  float pixel = 2.0 * F.view_scale / F.size.y * (CS_ORTHOGRAPHIC == 1 ? 1.0 : depth);
  float bias = depth_bias * pixel;
  if (halo_pass == 1) {
    // The band around the curve, `halo_gap` behind it: hides what lies further back.
    float halo_coverage = clamp(half_width + halo_width + 0.5 - offset, 0.0, 1.0);
    if (halo_coverage <= 0.0) discard;
    gl_FragDepth = window_depth(point, depth, halo_gap - bias);
    out_colour = vec4(halo_colour, halo_coverage);
    return;
  }
  float coverage = clamp(half_width + 0.5 - offset, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec3 t3 = mix(tangent_a, tangent_b, u);
  if (!(length(t3) > 0.0)) discard;
  vec3 tangent = normalize(t3);
  vec3 dir = CS_ORTHOGRAPHIC == 1 ? -F.back : normalize(point - F.eye);
  // Ranked as a tube: deeper by the cross-section off the centre line.
  float q = min(1.0, offset / half_width);
  gl_FragDepth = window_depth(point, depth, half_width * pixel * (1.0 - sqrt(1.0 - q * q)) - bias);
  Terms s = shade_curve(tangent, F.light, pattern_view(point, dir), F.pattern_up, segment_levels(),
                        mix(tint_a, tint_b, u));
  out_colour = vec4(s.colour, coverage);  // blended by coverage (attachment 0 only)
#if CS_AOVS
  out_terms = vec4(s.s_c, s.s_h, s.fade, s.alpha);
  out_normal = vec4(s.n_dot_l, tangent);
  out_depth = vec4(depth, 0.0, 0.0, 0.0);
#endif
#if CS_ANALYSIS
  out_analysis = vec4(0.0);  // not an analysed surface: its colour stays
#endif
}
