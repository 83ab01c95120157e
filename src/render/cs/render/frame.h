#pragma once
// A rendered image: RGB plus the requested AOV channels, row 0 at the top.
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cs/render/aov.h"

namespace cs::render {

struct Frame {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width * height * 3, linear values in [0, 1]
  std::vector<Aov> aovs;   // channel order as requested
  std::vector<float> aov_data;  // width * height * aovs.size(), channels interleaved
  // Empty, or over a transparent background (render_transparent) each pixel's coverage,
  // width * height, 0..1; rgb is then the colour of what covers it (not multiplied by it).
  std::vector<float> alpha;
  // A curvature map's colour range (the ends of its colour bar), as given or chosen.
  std::optional<std::pair<double, double>> analysis_range;

  Frame() = default;
  Frame(int w, int h, std::vector<Aov> channels);
  [[nodiscard]] std::size_t pixel(int x, int y) const {
    return static_cast<std::size_t>(y) * width + x;
  }
  // Value of channel c (index into aovs) at pixel (x, y).
  [[nodiscard]] float aov(int x, int y, std::size_t c) const {
    return aov_data[pixel(x, y) * aovs.size() + c];
  }
  // Removes channel `a` (a channel rendered for a pass over the frame, not asked for).
  void drop_aov(Aov a);
};

}  // namespace cs::render
