#include "analysis_map.h"

#include <utility>

namespace cs::render {

void add_map_colours(Frame& frame, const RenderSettings& s, const std::vector<float>& value,
                     const std::vector<float>& light) {
  const auto spp = static_cast<std::size_t>(s.spp);
  std::pair<double, double> range{0, 1};
  if (s.analysis.kind == core::AnalysisKind::Curvature) {
    if (s.analysis.range) {
      range = *s.analysis.range;
    } else {
      std::vector<double> centre;
      for (std::size_t i = 0; i < value.size(); i += spp)
        if (light[i] != 0) centre.push_back(value[i]);
      range = core::automatic_range(std::move(centre), s.analysis);
    }
    frame.analysis_range = range;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (light[i] == 0) continue;
    const core::Rgb c = core::analysis_colour(value[i], range, s.analysis) * (double{light[i]} / static_cast<double>(spp));
    float* out = &frame.rgb[3 * (i / spp)];
    for (int ch = 0; ch < 3; ++ch) out[ch] = static_cast<float>(out[ch] + c[ch]);
  }
}

}  // namespace cs::render
