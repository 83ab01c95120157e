#include "cs/core/shading_model.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "cs/core/hatching.h"
#include "cs/core/reflection.h"
#include "cs/core/reflection_lines.h"

namespace cs::core {


struct ShadingModel::Tables {
  MappingTable1D cycle_1d, hatch_1d;
  MappingTable2D cycle_2d, hatch_2d;
  Tables(const ShadingParams& p)
      : cycle_1d(p.cycle.g, recommended_samples(p.cycle.g)),
        hatch_1d(p.hatch.g, recommended_samples(p.hatch.g)),
        cycle_2d(p.cycle.g, recommended_samples(p.cycle.g), kTableRowsPerLevel),
        hatch_2d(p.hatch.g, recommended_samples(p.hatch.g), kTableRowsPerLevel) {}
};

ShadingModel::ShadingModel(ShadingParams params, Eval eval)
    : params_(std::move(params)), eval_(eval) {
  if (eval_ == Eval::Lut) tables_ = std::make_unique<Tables>(params_);
}
ShadingModel::~ShadingModel() = default;
ShadingModel::ShadingModel(ShadingModel&&) noexcept = default;
ShadingModel& ShadingModel::operator=(ShadingModel&&) noexcept = default;

double pattern_argument(double cosine, bool arccos) {
  const double d = std::clamp(cosine, -1.0, 1.0);
  return arccos ? std::acos(d) : (1.0 - d) * kPi / 2.0;
}

MappingValue ShadingModel::cycle_value(double argument, double level) const {
  if (tables_) return level > 0 ? tables_->cycle_2d.lookup(argument, level)
                                : tables_->cycle_1d.lookup(argument);
  return level > 0 ? evaluate_at_level(params_.cycle.g, argument, level)
                   : evaluate(params_.cycle.g, argument);
}

MappingValue ShadingModel::hatch_value(double argument, double level) const {
  if (tables_) return level > 0 ? tables_->hatch_2d.lookup(argument, level)
                                : tables_->hatch_1d.lookup(argument);
  return level > 0 ? evaluate_at_level(params_.hatch.g, argument, level)
                   : evaluate(params_.hatch.g, argument);
}

PatternArguments ShadingModel::arguments(const SurfacePoint& p) const {
  PatternArguments a;
  const Vec3 r = mirror_reflection(p.normal, p.to_light);
  a.r_dot_v = std::clamp(glm::dot(r, p.to_viewer), -1.0, 1.0);
  if (params_.pattern == Pattern::Zebra || params_.pattern == Pattern::HighlightLines) {
    // Reflection (or highlight) lines replace alpha; they have no hatching (0 where the
    // angle is undefined).
    const auto z = params_.pattern == Pattern::Zebra
                       ? reflection_line_cosine(p.normal, p.to_viewer, p.up, params_.zebra.vertical)
                       : tube_angle_cosine(p.normal, p.to_viewer, p.up, params_.zebra.vertical);
    a.cycle = pattern_argument(z.value_or(1.0), params_.cycle.arccos);
    return a;
  }
  if (params_.pattern == Pattern::Isophotes) {  // lines of constant N.L
    a.cycle = pattern_argument(std::clamp(glm::dot(p.normal, p.to_light), -1.0, 1.0), params_.cycle.arccos);
    return a;
  }
  a.cycle = pattern_argument(a.r_dot_v, params_.cycle.arccos);
  if (const auto c = hatch_cosine_3d(r, a.r_dot_v, p.to_viewer, p.up)) {
    a.hatch = pattern_argument(*c, params_.cycle.arccos);
    a.hatch_defined = true;
  }
  return a;
}

PatternArguments ShadingModel::colour_arguments(const SurfacePoint& p) const {
  if (params_.pattern == Pattern::Hatched || params_.pattern == Pattern::Zebra ||
      params_.pattern == Pattern::HighlightLines || params_.pattern == Pattern::Isophotes)
    return arguments(p);
  PatternArguments a;
  a.r_dot_v = std::clamp(glm::dot(mirror_reflection(p.normal, p.to_light), p.to_viewer), -1.0, 1.0);
  if (params_.pattern == Pattern::Cycle) a.cycle = pattern_argument(a.r_dot_v, params_.cycle.arccos);
  return a;
}

PatternArguments ShadingModel::curve_arguments(const CurvePoint& p) const {
  PatternArguments a;
  a.r_dot_v = std::clamp(curve_reflection_cosine(p.tangent, p.to_light, p.to_viewer), -1.0, 1.0);
  if (params_.pattern == Pattern::Zebra || params_.pattern == Pattern::HighlightLines) {
    // A curve as a thin tube: the normal in the plane of V and T (its reflection lines', and
    // its highlight lines' own).
    const auto z = params_.pattern == Pattern::Zebra
                       ? curve_reflection_line_cosine(p.tangent, p.to_viewer, p.up, params_.zebra.vertical)
                       : curve_normal_tube_cosine(p.tangent, p.to_viewer, p.up, params_.zebra.vertical);
    a.cycle = pattern_argument(z.value_or(1.0), params_.cycle.arccos);
    return a;
  }
  if (params_.pattern == Pattern::Isophotes) {  // the illuminated line's diffuse term sqrt(1 - (L.T)^2)
    const double lt = std::clamp(glm::dot(p.to_light, p.tangent), -1.0, 1.0);
    a.cycle = pattern_argument(std::sqrt(1.0 - lt * lt), params_.cycle.arccos);
    return a;
  }
  a.cycle = pattern_argument(a.r_dot_v, params_.cycle.arccos);
  if (const auto c = curve_hatch_cosine(p.tangent, p.to_viewer, p.up)) {
    a.hatch = pattern_argument(*c, params_.cycle.arccos);
    a.hatch_defined = true;
  }
  return a;
}

ShadingTerms ShadingModel::shade_curve(const CurvePoint& p, const Levels& levels, bool all_terms, const Rgb& tint) const {
  const double l_dot_t = std::clamp(glm::dot(p.to_light, p.tangent), -1.0, 1.0);
  return terms(curve_arguments(p), std::sqrt(1.0 - l_dot_t * l_dot_t), levels, all_terms, tint);
}

ShadingTerms ShadingModel::shade(const SurfacePoint& p, const Levels& levels, bool all_terms, const Rgb& tint) const {
  ShadingTerms t = terms(all_terms ? arguments(p) : colour_arguments(p), glm::dot(p.normal, p.to_light), levels,
                         all_terms, tint);
  const SilhouetteParams& s = params_.silhouette;
  if (s.enabled && glm::dot(p.normal, p.to_viewer) < s.threshold) t.colour = s.colour;
  return t;
}

ShadingTerms ShadingModel::shade_at(const SurfacePoint& p, const PatternArguments& a, const Levels& levels,
                                    bool all_terms) const {
  ShadingTerms t = terms(a, glm::dot(p.normal, p.to_light), levels, all_terms);
  const SilhouetteParams& s = params_.silhouette;
  if (s.enabled && glm::dot(p.normal, p.to_viewer) < s.threshold) t.colour = s.colour;
  return t;
}

ShadingTerms ShadingModel::terms(const PatternArguments& a, double diffuse_cosine, const Levels& levels,
                                 bool all_terms, const Rgb& tint) const {
  const ShadingParams& q = params_;
  ShadingTerms t;
  t.n_dot_l = diffuse_cosine;
  // alpha is arccos(R.V) in every mode; with arccos on, the cycle argument of Phong, cycle
  // and hatched shading is that already (as the shaders take it).
  const bool alpha_is_cycle = q.cycle.arccos && (q.pattern == Pattern::None || q.pattern == Pattern::Cycle ||
                                                 q.pattern == Pattern::Hatched);
  if (all_terms) t.alpha = alpha_is_cycle ? a.cycle : std::acos(a.r_dot_v);

  const bool need_cycle = all_terms || q.pattern != Pattern::None;
  const bool need_hatch = all_terms || q.pattern == Pattern::Hatched;
  const MappingValue c = need_cycle ? cycle_value(a.cycle, levels.cycle) : MappingValue{};
  const MappingValue h = need_hatch ? hatch_value(a.hatch, levels.hatch) : MappingValue{};
  t.s_c = c.sum;
  t.s_h = h.sum;
  t.fade = need_hatch && a.hatch_defined ? hatch_fade(q.cycle.g, a.cycle) : 0.0;

  Rgb colour{0.0};
  if (q.base == Base::Phong) colour += tint * phong_diffuse(q.phong, t.n_dot_l);  // = tinted()'s
  if (q.base == Base::CoolWarm) {
    CoolWarmParams cw = q.cool_warm;
    cw.object *= tint;
    colour += cool_warm(cw, t.n_dot_l);
  }
  if (q.highlights)
    colour += Rgb{phong_specular(q.phong, t.n_dot_l, a.r_dot_v)};

  if (q.pattern != Pattern::None) {
    Rgb pattern = c.rgb;
    if (q.pattern == Pattern::Hatched) {
      const double k = q.hatch.strength * t.fade;
      if (q.hatch.combine == HatchCombine::Modulate)
        pattern = c.rgb * (Rgb{1.0} + k * (h.rgb - Rgb{1.0}));
      else
        pattern = c.rgb + k * (h.rgb - q.hatch.g.gap);
    }
    colour += q.cycle.strength * lambert_weight(q.cycle.lambert_weight, t.n_dot_l) * pattern;
  }
  t.colour = glm::clamp(colour, Rgb{0.0}, Rgb{1.0});
  return t;
}

}  // namespace cs::core
