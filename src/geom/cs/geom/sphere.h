#pragma once
#include "cs/geom/analytic_surface.h"

namespace cs::geom {

// A sphere, intersected in closed form; normal (p - centre) / radius.
class Sphere : public AnalyticSurface {
 public:
  explicit Sphere(Vec3 centre = Vec3{0}, double radius = 1.0) : centre_(centre), radius_(radius) {}
  [[nodiscard]] std::optional<SurfaceHit> intersect(const Ray& ray, double t_min,
                                                    double t_max) const override;
  [[nodiscard]] Bounds bounds() const override;
  // 1/radius both ways (every point an umbilic: the directions are an arbitrary tangent pair).
  [[nodiscard]] std::optional<core::Curvature> curvature(const Vec3& p) const override;
  [[nodiscard]] std::optional<ShaderForm> shader_form() const override {
    ShaderForm f;
    f.params[0] = glm::dvec4(centre_, radius_);
    return f;
  }

 private:
  Vec3 centre_;
  double radius_;
};

// Nearest root of |o + t d - c| = r in (t_min, t_max); nullopt if none.
[[nodiscard]] std::optional<double> intersect_sphere(const Ray& ray, const Vec3& centre,
                                                     double radius, double t_min, double t_max);

}  // namespace cs::geom
