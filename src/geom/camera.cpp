#include "cs/geom/camera.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {

double Bounds::radius() const { return 0.5 * glm::length(hi - lo); }

bool clip_to_bounds(const Ray& ray, const Bounds& box, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    const double inv = 1.0 / ray.direction[a];
    double near = (box.lo[a] - ray.origin[a]) * inv;
    double far = (box.hi[a] - ray.origin[a]) * inv;
    if (near > far) std::swap(near, far);
    if (!std::isnan(near)) t0 = std::max(t0, near);
    if (!std::isnan(far)) t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

namespace {
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

std::string validate(const Camera& c) {
  if (!finite(c.eye) || !finite(c.target) || !finite(c.up)) return "camera vectors must be finite";
  const Vec3 forward = c.target - c.eye;
  if (glm::length(forward) < 1e-12) return "camera eye and target coincide";
  if (glm::length(c.up) < 1e-12) return "camera up vector is zero";
  if (glm::length(glm::cross(glm::normalize(forward), glm::normalize(c.up))) < 1e-9)
    return "camera up vector is parallel to the view direction";
  if (c.projection == Projection::Perspective &&
      !(c.fov_y > core::radians(0.1) && c.fov_y < core::radians(179)))
    return "field of view must be between 0.1 and 179 degrees";
  if (c.projection == Projection::Orthographic && !(c.view_height > 0 && std::isfinite(c.view_height)))
    return "orthographic view height must be a positive number";
  return {};
}

CameraFrame camera_frame(const Camera& c) {
  CameraFrame f;
  f.back = glm::normalize(c.eye - c.target);
  f.right = glm::normalize(glm::cross(c.up, f.back));
  f.up = glm::cross(f.back, f.right);
  return f;
}

Ray primary_ray(const Camera& c, const CameraFrame& f, int width, int height, double x, double y) {
  return PrimaryRays(c, f, width, height)(x, y);
}

PrimaryRays::PrimaryRays(const Camera& camera, const CameraFrame& frame, int width, int height)
    : camera_(camera),
      frame_(frame),
      width_(width),
      height_(height),
      aspect_(static_cast<double>(width) / height),
      scale_(camera.projection == Projection::Orthographic ? 0.5 * camera.view_height : std::tan(0.5 * camera.fov_y)) {}

Ray PrimaryRays::operator()(double x, double y) const {
  // Image plane coordinates in [-aspect, aspect] x [-1, 1], y up.
  const double u = (2.0 * x / width_ - 1.0) * aspect_;
  const double v = 1.0 - 2.0 * y / height_;
  const CameraFrame& f = frame_;
  if (camera_.projection == Projection::Orthographic) return {camera_.eye + scale_ * (u * f.right + v * f.up), -f.back};
  return {camera_.eye, glm::normalize(scale_ * (u * f.right + v * f.up) - f.back)};
}

}  // namespace cs::geom

namespace cs::geom {

std::optional<ImagePoint> project_to_image(const Camera& c, const CameraFrame& f, int width, int height,
                                           const Vec3& point) {
  const Vec3 d = point - c.eye;
  const double depth = -glm::dot(d, f.back);
  double u = glm::dot(d, f.right), v = glm::dot(d, f.up);
  if (c.projection == Projection::Orthographic) {
    const double half = 0.5 * c.view_height;
    u /= half;
    v /= half;
  } else {
    if (!(depth > 0)) return std::nullopt;
    const double t = std::tan(0.5 * c.fov_y);
    u /= depth * t;
    v /= depth * t;
  }
  const double aspect = static_cast<double>(width) / height;
  return ImagePoint{(u / aspect + 1.0) * 0.5 * width, (1.0 - v) * 0.5 * height, depth};
}

}  // namespace cs::geom
