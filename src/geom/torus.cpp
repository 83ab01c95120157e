#include "cs/geom/torus.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {

constexpr int kMaxSteps = 4000;
constexpr double kHitDistance = 1e-12;

double Torus::distance(const Vec3& p) const {
  const double q = std::hypot(p.x, p.y) - major_;
  return std::hypot(q, p.z) - minor_;
}

Vec3 Torus::normal(const Vec3& p) const {
  const double rho = std::hypot(p.x, p.y);
  // Nearest point of the core circle, then outwards from it.
  const Vec3 core = rho > 0 ? Vec3{p.x / rho * major_, p.y / rho * major_, 0} : Vec3{major_, 0, 0};
  return glm::normalize(p - core);
}

std::optional<core::Curvature> Torus::curvature(const Vec3& p) const {
  const double rho = std::hypot(p.x, p.y);
  if (!(rho > 0)) return std::nullopt;
  const Vec3 n = normal(p);
  const Vec3 along_ring{-p.y / rho, p.x / rho, 0};
  const double cos_v = (n.x * p.x + n.y * p.y) / rho;  // the normal's outward radial part
  core::Curvature c;
  c.k1 = 1.0 / minor_;
  c.k2 = cos_v / (major_ + minor_ * cos_v);
  c.d1 = glm::cross(n, along_ring);  // around the tube
  c.d2 = glm::cross(n, c.d1);
  return c;
}

Bounds Torus::bounds() const {
  const double outer = major_ + minor_;
  return {Vec3{-outer, -outer, -minor_}, Vec3{outer, outer, minor_}};
}

std::optional<SurfaceHit> Torus::intersect(const Ray& ray, double t_min, double t_max) const {
  double t0 = t_min, t1 = t_max;
  if (!clip_to_bounds(ray, bounds(), t0, t1)) return std::nullopt;
  double t = std::max(t0, t_min);
  for (int i = 0; i < kMaxSteps && t <= t1; ++i) {
    const double d = distance(ray.at(t));
    if (std::abs(d) < kHitDistance) {
      if (t <= t_min) return std::nullopt;
      return SurfaceHit{t, normal(ray.at(t))};
    }
    // The distance is exact, so a step of |d| never passes the surface.
    t += std::abs(d);
  }
  return std::nullopt;
}

}  // namespace cs::geom
