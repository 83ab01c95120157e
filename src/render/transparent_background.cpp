#include "cs/render/transparent_background.h"

#include <algorithm>
#include <functional>

namespace cs::render {

Frame render_transparent(Renderer& renderer, const geom::Scene& scene, RenderSettings settings,
                         const LineStyle& style) {
  const auto progress = settings.progress;
  const auto half = [&](double offset) -> std::function<void(double)> {
    if (!progress) return {};
    return [=](double f) { progress(offset + 0.5 * f); };
  };
  settings.background = core::Rgb{0, 0, 0};
  settings.progress = half(0.0);
  Frame out = render_with_lines(renderer, scene, settings, style);
  settings.background = core::Rgb{1, 1, 1};
  settings.aovs.clear();  // the first render has them
  settings.progress = half(0.5);
  const Frame white = render_with_lines(renderer, scene, settings, style);
  const std::size_t pixels = static_cast<std::size_t>(out.width) * out.height;
  out.alpha.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    float* black = &out.rgb[3 * i];
    double seen_background = 0;  // white - black = (1 - coverage) in every channel
    for (int c = 0; c < 3; ++c) seen_background += white.rgb[3 * i + c] - black[c];
    const float a = std::clamp(1.0f - static_cast<float>(seen_background / 3), 0.0f, 1.0f);
    out.alpha[i] = a;
    for (int c = 0; c < 3; ++c) black[c] = a > 0 ? black[c] / a : 0.0f;
  }
  return out;
}

}  // namespace cs::render
