#pragma once
// A mouse drag in the view: orbit, pan or move the light by the distance from where the
// drag began, not by the sum of per-frame steps. The same drag gives the same view at any
// frame rate: a slow frame (470 ms on a big part under llvmpipe) or events merged into
// one frame cannot turn it further, and a pitch held at its limit comes back exactly.
#include <cs/core/math.h>

#include "cs/view/orbit_camera.h"

namespace cs::view {

class DragGesture {
 public:
  enum class Kind { Orbit, Pan, Light };

  // Starts a drag at cursor (x, y) from this camera and light (camera space, unit).
  void begin(Kind kind, double x, double y, const OrbitCamera& camera, const core::Vec3& light);
  void end() { active_ = false; }
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] Kind kind() const { return kind_; }

  // The camera with the cursor at (x, y), in a view `height` pixels high (Orbit and Pan;
  // the camera at the start for Light).
  [[nodiscard]] OrbitCamera camera_at(double x, double y, int height) const;
  // The light with the cursor at (x, y) (Light; the light at the start otherwise).
  [[nodiscard]] core::Vec3 light_at(double x, double y, int height) const;

 private:
  bool active_ = false;
  Kind kind_ = Kind::Orbit;
  double x0_ = 0, y0_ = 0;
  OrbitCamera camera0_;
  core::Vec3 light0_{0, 0, 1};
};

}  // namespace cs::view
