#pragma once
// The pixels near a segment of the image, for the passes that draw lines (line_overlay.cpp,
// cpu/curve_pass.cpp) so that both cover the same pixels the same way.
#include <algorithm>
#include <cmath>

#include <cs/geom/camera.h>

namespace cs::render {

// Calls visit(x, y, u, offset) for every pixel of the rows [row_lo, row_hi) and columns
// [0, width) whose centre lies closer than `reach` pixels to the segment a-b: u in [0, 1]
// is where on the segment its nearest point is, offset the distance to it.
template <class Visit>
void for_each_pixel_near(const geom::ImagePoint& a, const geom::ImagePoint& b, double reach, int width, int row_lo,
                         int row_hi, Visit&& visit) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
  const int y0 = std::max(row_lo, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
  const int y1 = std::min(row_hi - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
      const double u = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double offset = std::hypot(px - u * dx, py - u * dy);
      if (offset < reach) visit(x, y, u, offset);
    }
}

}  // namespace cs::render
