#include "cs/view/view_layout.h"

#include <algorithm>
#include <cmath>

namespace cs::view {

int panel_width(int window_width, int wanted) {
  return std::clamp(wanted, 0, static_cast<int>(0.45 * window_width));
}

ViewRect view_area(int window_width, int window_height, bool panels_shown, int wanted_panel_width) {
  const int left = panels_shown ? panel_width(window_width, wanted_panel_width) : 0;
  return {left, 0, std::max(window_width - left, 1), std::max(window_height, 1)};
}

bool frame_pixel(const ViewRect& view, int frame_width, int frame_height, double px, double py, int& fx, int& fy) {
  if (!view.contains(px, py) || frame_width <= 0 || frame_height <= 0) return false;
  fx = std::min(static_cast<int>(std::floor((px - view.x) / view.width * frame_width)), frame_width - 1);
  fy = std::min(static_cast<int>(std::floor((py - view.y) / view.height * frame_height)), frame_height - 1);
  return true;
}

}  // namespace cs::view
