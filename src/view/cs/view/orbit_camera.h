#pragma once
// The viewer's camera as a turntable about the target: the eye at `distance` from it, in
// the direction of `yaw` about the scene's up axis and `pitch` above the horizon. Mouse
// motion maps to it as in ParaView and MeshLab: drag to orbit, shift- or middle-drag to
// pan, the wheel to zoom.
#include <cs/geom/camera.h>
#include <cs/geom/ray.h>
#include <cs/geom/standard_view.h>

namespace cs::view {

using geom::StandardView;  // the views of `--view` too

struct OrbitCamera {
  core::Vec3 target{0}, up{0, 0, 1};
  double distance = 4, yaw = 0, pitch = 0;  // radians; pitch within +-89 degrees
  double fov_y = 0.7;
  bool orthographic = false;
  double view_height = 2;  // orthographic

  // The orbit that reproduces `c` (its up made perpendicular to the view).
  static OrbitCamera from(const geom::Camera& c);
  [[nodiscard]] geom::Camera camera() const;

  // A drag of (dx, dy) pixels in a window `height` pixels high: half a turn per height.
  void orbit(double dx, double dy, int height);
  // Moves the target with the drag, so the point under the cursor follows it.
  void pan(double dx, double dy, int height);
  // Wheel steps: each brings the eye 10% nearer (or widens the orthographic view).
  void zoom(double steps);
  // From geom::standard_view_direction (front, top, side, iso), the pitch within +-89 degrees.
  void look_from(StandardView v);
};

// The light direction after a ctrl+drag of (dx, dy) pixels in a window `height` pixels high,
// in camera space (x right, y up, z towards the viewer): it follows the cursor, half a turn
// per window height about the view's up axis (dx) and right axis (dy). Unit length.
[[nodiscard]] core::Vec3 drag_light(const core::Vec3& direction, double dx, double dy, int height);

}  // namespace cs::view
