#pragma once
// An RGB float image for the report tests, filled with mid grey, with pixel access.
#include <cstddef>
#include <vector>

#include <cs/core/math.h>

namespace cs::report::test {

struct Image {
  int width, height;
  std::vector<float> rgb;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.5f) {}
  [[nodiscard]] core::Rgb at(int x, int y) const {
    const float* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
};

}  // namespace cs::report::test
