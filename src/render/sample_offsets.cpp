#include "cs/render/sample_offsets.h"

#include <cmath>

namespace cs::render {

std::pair<double, double> sample_offset(int s) {
  if (s == 0) return {0.5, 0.5};
  // R2 sequence (Roberts 2018): fractional parts of s / g and s / g^2, g the plastic number.
  constexpr double g = 1.32471795724474602596;
  const double x = 0.5 + s / g, y = 0.5 + s / (g * g);
  return {x - std::floor(x), y - std::floor(y)};
}

}  // namespace cs::render
