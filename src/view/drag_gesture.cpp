#include "cs/view/drag_gesture.h"

namespace cs::view {

void DragGesture::begin(Kind kind, double x, double y, const OrbitCamera& camera, const core::Vec3& light) {
  active_ = true;
  kind_ = kind;
  x0_ = x, y0_ = y;
  camera0_ = camera;
  light0_ = light;
}

OrbitCamera DragGesture::camera_at(double x, double y, int height) const {
  OrbitCamera c = camera0_;
  if (kind_ == Kind::Orbit) c.orbit(x - x0_, y - y0_, height);
  else if (kind_ == Kind::Pan) c.pan(x - x0_, y - y0_, height);
  return c;
}

core::Vec3 DragGesture::light_at(double x, double y, int height) const {
  return kind_ == Kind::Light ? drag_light(light0_, x - x0_, y - y0_, height) : light0_;
}

}  // namespace cs::view
