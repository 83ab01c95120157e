#include "cs/geom/sphere.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {

std::optional<double> intersect_sphere(const Ray& ray, const Vec3& centre, double radius,
                                       double t_min, double t_max) {
  const Vec3 oc = ray.origin - centre;
  const double b = glm::dot(oc, ray.direction);
  const double c = glm::dot(oc, oc) - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  // The numerically stable pair of roots (no cancellation in -b -/+ s).
  const double q = b > 0 ? -b - s : -b + s;
  double t0 = q, t1 = (q != 0) ? c / q : q;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > t_min && t0 < t_max) return t0;
  if (t1 > t_min && t1 < t_max) return t1;
  return std::nullopt;
}

std::optional<SurfaceHit> Sphere::intersect(const Ray& ray, double t_min, double t_max) const {
  const auto t = intersect_sphere(ray, centre_, radius_, t_min, t_max);
  if (!t) return std::nullopt;
  return SurfaceHit{*t, glm::normalize(ray.at(*t) - centre_)};
}

std::optional<core::Curvature> Sphere::curvature(const Vec3& p) const {
  const Vec3 n = glm::normalize(p - centre_);
  core::Curvature c;
  c.k1 = c.k2 = 1.0 / radius_;
  const Vec3 axis = std::abs(n.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  c.d1 = glm::normalize(glm::cross(axis, n));
  c.d2 = glm::cross(n, c.d1);
  return c;
}

Bounds Sphere::bounds() const { return {centre_ - Vec3{radius_}, centre_ + Vec3{radius_}}; }

}  // namespace cs::geom
