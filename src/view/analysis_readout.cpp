#include "cs/view/analysis_readout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cs/core/curvature.h>

namespace cs::view {

const std::vector<render::Aov>& readout_channels() {
  static const std::vector<render::Aov> channels{render::Aov::Mask, render::Aov::K1, render::Aov::K2,
                                                 render::Aov::Draft};
  return channels;
}

std::optional<std::string> readout(const render::Frame& frame, int x, int y) {
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return std::nullopt;
  const auto index = [&](render::Aov a) -> std::optional<std::size_t> {
    const auto it = std::find(frame.aovs.begin(), frame.aovs.end(), a);
    if (it == frame.aovs.end()) return std::nullopt;
    return static_cast<std::size_t>(it - frame.aovs.begin());
  };
  const auto mask = index(render::Aov::Mask), k1 = index(render::Aov::K1), k2 = index(render::Aov::K2),
             draft = index(render::Aov::Draft);
  if (!mask || !k1 || !k2 || !draft || frame.aov_data.empty()) return std::nullopt;
  if (frame.aov(x, y, *mask) == 0) return std::nullopt;
  char text[160];
  const double d = frame.aov(x, y, *draft);
  if (std::isnan(frame.aov(x, y, *k1))) {
    std::snprintf(text, sizeof text, "no curvature here  draft %.3g deg", d);
    return text;
  }
  core::Curvature c;
  c.k1 = frame.aov(x, y, *k1), c.k2 = frame.aov(x, y, *k2);
  using Q = core::CurvatureQuantity;
  std::snprintf(text, sizeof text, "k1 %.3g  k2 %.3g  H %.3g  K %.3g  radius %.3g  draft %.3g deg", c.k1, c.k2,
                core::value(c, Q::Mean), core::value(c, Q::Gauss), core::value(c, Q::Radius), d);
  return text;
}

}  // namespace cs::view
