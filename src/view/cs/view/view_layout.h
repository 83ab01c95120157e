#pragma once
// Where the viewer's 3D view goes: the panels are docked in a column at the window's left
// (they never cover the part), the view takes the rest, and a key hides the panels to give
// the view the whole window. The camera frames into the view's own rectangle.
namespace cs::view {

struct ViewRect {
  int x = 0, y = 0, width = 0, height = 0;  // window pixels, y down from the top

  [[nodiscard]] bool contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

// The panels' column width in a window `window_width` wide: `wanted`, but never more than
// 45% of the window (a small window keeps a view).
[[nodiscard]] int panel_width(int window_width, int wanted);

// The view's rectangle: right of the panels' column when they are shown, else the window.
[[nodiscard]] ViewRect view_area(int window_width, int window_height, bool panels_shown, int wanted_panel_width);

// The pixel of a frame `frame_width` x `frame_height` (rendered for `view`, perhaps at a
// lower resolution while moving) under the window point (px, py); false outside the view.
[[nodiscard]] bool frame_pixel(const ViewRect& view, int frame_width, int frame_height, double px, double py,
                               int& fx, int& fy);

}  // namespace cs::view
