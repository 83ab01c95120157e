#include "gpu_shading_params.h"

#include <cmath>

#include <cs/core/mapping_function.h>

namespace cs::render::gl {
namespace {

// core's enums go to the shaders by value: the layout's enums must say the same.
template <class A, class B>
constexpr bool same(A a, B b) {
  return static_cast<int>(a) == static_cast<int>(b);
}
static_assert(same(core::Pattern::None, GpuPattern::none) && same(core::Pattern::Cycle, GpuPattern::cycle) &&
              same(core::Pattern::Hatched, GpuPattern::hatched) && same(core::Pattern::Zebra, GpuPattern::zebra) &&
              same(core::Pattern::Isophotes, GpuPattern::isophotes) &&
              same(core::Pattern::HighlightLines, GpuPattern::highlight_lines));
static_assert(same(core::Base::None, GpuBase::none) && same(core::Base::Phong, GpuBase::phong) &&
              same(core::Base::CoolWarm, GpuBase::cool_warm));
static_assert(same(core::ProfileKind::Hat, GpuProfile::hat) && same(core::ProfileKind::Box, GpuProfile::box) &&
              same(core::ProfileKind::Gauss, GpuProfile::gauss) && same(core::ProfileKind::Ramp, GpuProfile::ramp));

GpuMapping pack_mapping(const core::MappingFunction& g, int first_row) {
  GpuMapping m;
  m.profile = static_cast<std::int32_t>(g.profile.kind);
  m.width = static_cast<float>(g.profile.width);
  m.spacing = static_cast<float>(g.spacing);
  m.last_index = static_cast<float>(g.last_index());
  m.gap_colour = v3(g.gap);
  m.support = static_cast<float>(g.profile.support());
  m.weight_count = static_cast<std::int32_t>(g.weights.size());
  m.colour_count = static_cast<std::int32_t>(g.colours.size());
  m.first_list_row = first_row;
  m.max_level = core::max_level(g);
  return m;
}

}  // namespace

GpuShadingParams pack_shading(const core::ShadingParams& p, bool lut) {
  GpuShadingParams g;
  g.pattern = static_cast<std::int32_t>(p.pattern);
  g.base = static_cast<std::int32_t>(p.base);
  g.highlights = p.highlights ? 1 : 0;
  g.hatch_combine = static_cast<std::int32_t>(p.hatch.combine == core::HatchCombine::Modulate ? GpuHatchCombine::modulate
                                                                                               : GpuHatchCombine::add);
  g.arccos = p.cycle.arccos ? 1 : 0;
  g.silhouettes = p.silhouette.enabled ? 1 : 0;
  g.eval = static_cast<std::int32_t>(lut ? GpuEval::lut : GpuEval::direct);
  g.zebra_vertical = p.zebra.vertical ? 1 : 0;
  g.ka = static_cast<float>(p.phong.ka);
  g.kd = static_cast<float>(p.phong.kd);
  g.ks = static_cast<float>(p.phong.ks);
  g.ns = static_cast<float>(p.phong.ns);
  g.phong_colour = v3(p.phong.colour);
  g.cycle_strength = static_cast<float>(p.cycle.strength);
  g.cool = v3(p.cool_warm.cool);
  g.lambert_weight = static_cast<float>(p.cycle.lambert_weight);
  g.warm = v3(p.cool_warm.warm);
  g.hatch_strength = static_cast<float>(p.hatch.strength);
  g.object = v3(p.cool_warm.object);
  g.cool_warm_a = static_cast<float>(p.cool_warm.a);
  g.silhouette_colour = v3(p.silhouette.colour);
  g.cool_warm_b = static_cast<float>(p.cool_warm.b);
  g.silhouette_threshold = static_cast<float>(p.silhouette.threshold);
  g.g_c = pack_mapping(p.cycle.g, 0);
  g.g_h = pack_mapping(p.hatch.g, 2);
  return g;
}

}  // namespace cs::render::gl
