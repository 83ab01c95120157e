#include "cs/view/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace cs::view {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPitch = 89.0 * kPi / 180.0;

// Two unit vectors that span the plane perpendicular to `up`, the first towards the side
// view (+x where it can be).
std::pair<core::Vec3, core::Vec3> horizon(const core::Vec3& up) {
  core::Vec3 e1 = core::Vec3{1, 0, 0} - up.x * up;
  if (glm::length(e1) < 1e-6) e1 = core::Vec3{0, 1, 0} - up.y * up;
  e1 = glm::normalize(e1);
  return {e1, glm::cross(up, e1)};
}

}  // namespace

OrbitCamera OrbitCamera::from(const geom::Camera& c) {
  OrbitCamera o;
  o.target = c.target;
  o.up = glm::length(c.up) > 0 ? glm::normalize(c.up) : core::Vec3{0, 0, 1};
  const core::Vec3 d = c.eye - c.target;
  o.distance = std::max(glm::length(d), 1e-9);
  const core::Vec3 dir = d / o.distance;
  o.pitch = std::clamp(std::asin(std::clamp(glm::dot(dir, o.up), -1.0, 1.0)), -kMaxPitch, kMaxPitch);
  const auto [e1, e2] = horizon(o.up);
  o.yaw = std::atan2(glm::dot(dir, e2), glm::dot(dir, e1));
  o.fov_y = c.fov_y;
  o.orthographic = c.projection == geom::Projection::Orthographic;
  o.view_height = c.view_height;
  return o;
}

geom::Camera OrbitCamera::camera() const {
  const auto [e1, e2] = horizon(up);
  const core::Vec3 dir = std::cos(pitch) * (std::cos(yaw) * e1 + std::sin(yaw) * e2) + std::sin(pitch) * up;
  geom::Camera c;
  c.eye = target + distance * dir;
  c.target = target;
  c.up = up;
  c.fov_y = fov_y;
  c.projection = orthographic ? geom::Projection::Orthographic : geom::Projection::Perspective;
  c.view_height = view_height;
  return c;
}

void OrbitCamera::orbit(double dx, double dy, int height) {
  const double per_pixel = kPi / std::max(height, 1);
  yaw -= dx * per_pixel;
  pitch = std::clamp(pitch + dy * per_pixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy, int height) {
  const geom::Camera c = camera();
  const geom::CameraFrame f = geom::camera_frame(c);
  // World units a pixel at the target's depth.
  const double span = orthographic ? view_height : 2 * distance * std::tan(0.5 * fov_y);
  const double per_pixel = span / std::max(height, 1);
  target += per_pixel * (-dx * f.right + dy * f.up);
}

void OrbitCamera::zoom(double steps) {
  const double factor = std::pow(0.9, steps);
  distance = std::max(distance * factor, 1e-6);
  view_height = std::max(view_height * factor, 1e-9);
}

void OrbitCamera::look_from(StandardView v) {
  const auto [e1, e2] = horizon(up);
  const core::Vec3 u = geom::standard_view_direction(v, up);
  pitch = std::clamp(std::asin(std::clamp(glm::dot(u, up), -1.0, 1.0)), -kMaxPitch, kMaxPitch);
  // Looking straight down, the yaw is the one of the front view (the model's back up on screen).
  const core::Vec3 level = std::abs(glm::dot(u, up)) > 0.999 ? geom::standard_view_direction(StandardView::Front, up) : u;
  yaw = std::atan2(glm::dot(level, e2), glm::dot(level, e1));
}

core::Vec3 drag_light(const core::Vec3& direction, double dx, double dy, int height) {
  const double per_pixel = kPi / std::max(height, 1);
  // Right: about +y, so that a drag to the right moves the light to the right (x grows).
  const glm::dmat4 yaw = glm::rotate(glm::dmat4(1.0), dx * per_pixel, core::Vec3{0, 1, 0});
  // Down: about +x, so that a drag down (dy > 0) moves the light down (y falls).
  const glm::dmat4 pitch = glm::rotate(glm::dmat4(1.0), dy * per_pixel, core::Vec3{1, 0, 0});
  return glm::normalize(core::Vec3(pitch * yaw * glm::dvec4(glm::normalize(direction), 0.0)));
}

}  // namespace cs::view
