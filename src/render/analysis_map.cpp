#include "analysis_map.h"

#include <utility>

namespace cs::render {

std::pair<double, double> map_range(const RenderSettings& s, const std::vector<float>& value,
                                    const std::vector<float>& light, int spp) {
  if (s.analysis.kind != core::AnalysisKind::Curvature) return {0, 1};
  if (s.analysis.range) return *s.analysis.range;
  std::vector<double> centre;
  for (std::size_t i = 0; i < value.size(); i += static_cast<std::size_t>(spp))
    if (light[i] != 0) centre.push_back(value[i]);
  return core::automatic_range(std::move(centre), s.analysis);
}

core::Rgb map_colour(double value, double light, std::pair<double, double> range, const RenderSettings& s) {
  return core::analysis_colour(value, range, s.analysis) * light;
}

void add_map_colours(Frame& frame, const RenderSettings& s, const std::vector<float>& value,
                     const std::vector<float>& light) {
  const auto spp = static_cast<std::size_t>(s.spp);
  const std::pair<double, double> range = map_range(s, value, light, s.spp);
  if (s.analysis.kind == core::AnalysisKind::Curvature) frame.analysis_range = range;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (light[i] == 0) continue;
    const core::Rgb c = map_colour(value[i], light[i], range, s) / static_cast<double>(spp);
    float* out = &frame.rgb[3 * (i / spp)];
    for (int ch = 0; ch < 3; ++ch) out[ch] = static_cast<float>(out[ch] + c[ch]);
  }
}

}  // namespace cs::render
