#include "gpu_shading_params.h"

#include <cmath>

#include <cs/core/mapping_function.h>

namespace cs::render::gl {
namespace {

GpuMapping pack_mapping(const core::MappingFunction& g, int first_row) {
  GpuMapping m;
  m.shape = v4(static_cast<int>(g.profile.kind), g.profile.width, g.spacing, g.last_index());
  m.gap = v4(g.gap, g.profile.support());
  m.lists = {static_cast<std::int32_t>(g.weights.size()), static_cast<std::int32_t>(g.colours.size()), first_row,
             core::max_level(g)};
  return m;
}

}  // namespace

GpuShadingParams pack_shading(const core::ShadingParams& p, bool lut) {
  GpuShadingParams g;
  g.modes = {static_cast<int>(p.pattern), static_cast<int>(p.base), p.highlights ? 1 : 0,
             p.hatch.combine == core::HatchCombine::Modulate ? 0 : 1};
  g.flags = {p.cycle.arccos ? 1 : 0, p.silhouette.enabled ? 1 : 0, lut ? 1 : 0, p.zebra.vertical ? 1 : 0};
  g.phong = v4(p.phong.ka, p.phong.kd, p.phong.ks, p.phong.ns);
  g.phong_colour = v4(p.phong.colour);
  g.cool = v4(p.cool_warm.cool);
  g.warm = v4(p.cool_warm.warm);
  g.object = v4(p.cool_warm.object);
  g.cool_warm_ab = v4(p.cool_warm.a, p.cool_warm.b);
  g.cycle_terms = v4(p.cycle.strength, p.cycle.lambert_weight);
  g.hatch_terms = v4(p.hatch.strength);
  g.silhouette = v4(p.silhouette.colour, p.silhouette.threshold);
  g.g_c = pack_mapping(p.cycle.g, 0);
  g.g_h = pack_mapping(p.hatch.g, 2);
  return g;
}

}  // namespace cs::render::gl
