#include "pattern_levels.h"

#include <cmath>

#include <cs/core/mapping_table.h>

namespace cs::render {

QuadPartners quad_partners(int x, int y, int width, int height) {
  const auto partner = [](int i, int n) {
    const int j = i ^ 1;
    return j < n ? j : i - 1;  // the last of an odd count pairs backwards
  };
  const auto other = [](int i, int partner_i, int n) {
    const int j = 2 * i - partner_i;
    return (j >= 0 && j < n) ? j : partner_i;
  };
  const int gl_row = height - 1 - y;
  const int px = partner(x, width), gl_py = partner(gl_row, height);
  return {px, height - 1 - gl_py, other(x, px, width), height - 1 - other(gl_row, gl_py, height)};
}

core::Levels pixel_levels(const core::PatternArguments& at, const std::optional<core::PatternArguments>& along_x,
                          const std::optional<core::PatternArguments>& along_y, const core::ShadingParams& params,
                          double min_spacing_px) {
  // The length of the screen-space gradient: maxima spacing / |grad| is their distance on
  // screen across the stripes, whatever the stripes' direction.
  double rate_c = 0, rate_h = 0;
  for (const auto& n : {along_x, along_y}) {
    if (!n) continue;
    rate_c += (n->cycle - at.cycle) * (n->cycle - at.cycle);
    rate_h += (n->hatch - at.hatch) * (n->hatch - at.hatch);
  }
  rate_c = std::sqrt(rate_c), rate_h = std::sqrt(rate_h);
  return {core::level_from_rate(params.cycle.g, rate_c, min_spacing_px),
          core::level_from_rate(params.hatch.g, rate_h, min_spacing_px)};
}

}  // namespace cs::render
