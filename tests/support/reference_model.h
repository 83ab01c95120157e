#pragma once
// An independent, deliberately naive evaluation of the spec's formulas for tests: every
// maximum summed (no support window), prototypes written out again, vectors by hand.
// It shares no code with cs::core beyond the parameter structs; the colour follows
// docs/model.md, written out again.
#include <algorithm>
#include <cmath>

#include <cs/core/mapping_function.h>
#include <cs/core/shading_params.h>

namespace cs::test {

inline double ref_prototype(core::ProfileKind kind, double w, double x) {
  switch (kind) {
    case core::ProfileKind::Hat: return std::fabs(x) < w ? 1.0 - std::fabs(x) / w : 0.0;
    case core::ProfileKind::Box: return std::fabs(x) < w ? 1.0 : 0.0;
    case core::ProfileKind::Gauss: return std::exp(-0.5 * (x / w) * (x / w));
    case core::ProfileKind::Ramp: return (0.0 <= x && x < w) ? (w - x) / w : 0.0;
  }
  return NAN;
}

// Eq. 3 with all imax + 1 terms, imax = floor(pi / spacing) unless given, unit weights
// unless given (cyclic).
inline double ref_mapping(const core::MappingFunction& g, double alpha) {
  const int imax = g.imax ? *g.imax : static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  double sum = 0;
  for (int i = 0; i <= imax; ++i) {
    const double w = g.weights.empty() ? 1.0 : g.weights[i % g.weights.size()];
    sum += w * ref_prototype(g.profile.kind, g.profile.width, alpha - i * g.spacing);
  }
  return sum;
}

// g_c at the anti-aliasing level lambda, written out from docs/model.md: level l has spacing
// 2^l s, maxima i = 0 .. imax / 2^l taking the weight of level-0 maximum i 2^l; lambda =
// l + t blends levels l and l + 1 with weight t, both with prototype width w 2^lambda.
inline double ref_filtered_mapping(const core::MappingFunction& g, double alpha, double lambda) {
  const int imax0 = g.imax ? *g.imax : static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  const double width = g.profile.width * std::exp2(lambda);
  const auto level = [&](int l) {
    const int stride = 1 << l;
    double sum = 0;
    for (int i = 0; i <= imax0 / stride; ++i) {
      const double w = g.weights.empty() ? 1.0 : g.weights[(i * stride) % g.weights.size()];
      sum += w * ref_prototype(g.profile.kind, width, alpha - i * stride * g.spacing);
    }
    return sum;
  };
  const int l = static_cast<int>(std::floor(lambda));
  const double t = lambda - l;
  return t > 0 ? (1 - t) * level(l) + t * level(l + 1) : level(l);
}

struct V3 {
  double x, y, z;
};
inline double ref_dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 ref_scale(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 ref_sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 ref_cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 ref_unit(V3 a) { return ref_scale(1.0 / std::sqrt(ref_dot(a, a)), a); }

struct C3 {
  double r, g, b;
};
inline C3 ref_add(C3 a, C3 b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
inline C3 ref_mul(C3 a, C3 b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }
inline C3 ref_scale(double s, C3 a) { return {s * a.r, s * a.g, s * a.b}; }
inline C3 ref_rgb(const core::Rgb& c) { return {c.r, c.g, c.b}; }

// The pattern colour P = gap + sum_i w_i p(alpha - i spacing) (colour_i - gap), all imax + 1
// terms, colours and weights repeated cyclically (white and 1 when none are given).
inline C3 ref_pattern(const core::MappingFunction& g, double alpha) {
  const int imax = g.imax ? *g.imax : static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  C3 c = ref_rgb(g.gap);
  for (int i = 0; i <= imax; ++i) {
    const double w = g.weights.empty() ? 1.0 : g.weights[i % g.weights.size()];
    const C3 colour = g.colours.empty() ? C3{1, 1, 1} : ref_rgb(g.colours[i % g.colours.size()]);
    const double k = w * ref_prototype(g.profile.kind, g.profile.width, alpha - i * g.spacing);
    c = ref_add(c, ref_scale(k, ref_add(colour, ref_scale(-1, ref_rgb(g.gap)))));
  }
  return c;
}

// The fade of the hatching: 1 - clamp(p(alpha) + p(alpha - imax spacing)) with g_c's prototype.
inline double ref_fade(const core::MappingFunction& g, double alpha) {
  const int imax = g.imax ? *g.imax : static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  const double ends = ref_prototype(g.profile.kind, g.profile.width, alpha) +
                      ref_prototype(g.profile.kind, g.profile.width, alpha - imax * g.spacing);
  return 1 - std::clamp(ends, 0.0, 1.0);
}

// A surface point's colour as docs/model.md "Putting the colour together" writes it, for a
// cycle or hatched pattern without anti-aliasing: `cycle_arg` and `hatch_arg` are the
// patterns' arguments (NaN hatch_arg: the hatching is undefined there), nl = N.L, rv = R.V,
// nv = N.V. The fade is taken at g_c's own argument (alpha, or (1 - R.V) pi / 2 without the
// arccos: 0 at R.V = +-1 either way).
inline C3 ref_colour(const core::ShadingParams& q, double nl, double rv, double nv, double cycle_arg,
                     double hatch_arg) {
  if (q.silhouette.enabled && nv < q.silhouette.threshold) return ref_rgb(q.silhouette.colour);
  const double d = std::max(0.0, nl);
  C3 c{0, 0, 0};
  if (q.base == core::Base::Phong) c = ref_scale(q.phong.ka + q.phong.kd * d, ref_rgb(q.phong.colour));
  if (q.base == core::Base::CoolWarm) {
    const auto& w = q.cool_warm;
    const double t = (1 + nl) / 2;
    c = ref_add(ref_scale(t, ref_add(ref_rgb(w.warm), ref_scale(w.b, ref_rgb(w.object)))),
                ref_scale(1 - t, ref_add(ref_rgb(w.cool), ref_scale(w.a, ref_rgb(w.object)))));
  }
  if (q.highlights && nl > 0 && rv > 0) {
    const double spec = q.phong.ks * std::pow(rv, q.phong.ns);
    c = ref_add(c, C3{spec, spec, spec});
  }
  C3 p = ref_pattern(q.cycle.g, cycle_arg);
  if (q.pattern == core::Pattern::Hatched) {
    const double k = std::isnan(hatch_arg) ? 0.0 : q.hatch.strength * ref_fade(q.cycle.g, cycle_arg);
    const C3 h = std::isnan(hatch_arg) ? C3{0, 0, 0} : ref_pattern(q.hatch.g, hatch_arg);
    if (q.hatch.combine == core::HatchCombine::Modulate)
      p = ref_mul(p, ref_add(C3{1, 1, 1}, ref_scale(k, ref_add(h, C3{-1, -1, -1}))));
    else
      p = ref_add(p, ref_scale(k, ref_add(h, ref_scale(-1, ref_rgb(q.hatch.g.gap)))));
  }
  const double weight = q.cycle.lambert_weight * d + (1 - q.cycle.lambert_weight);
  if (q.pattern != core::Pattern::None) c = ref_add(c, ref_scale(q.cycle.strength * weight, p));
  return {std::clamp(c.r, 0.0, 1.0), std::clamp(c.g, 0.0, 1.0), std::clamp(c.b, 0.0, 1.0)};
}

}  // namespace cs::test
