#pragma once
#include "cs/geom/analytic_surface.h"

namespace cs::geom {

// A torus about the z axis through the origin: major radius R, minor radius r.
// Intersected by sphere tracing its exact distance function down to 1e-12, then the
// normal is the exact gradient at the hit.
class Torus : public AnalyticSurface {
 public:
  Torus(double major = 1.0, double minor = 0.4) : major_(major), minor_(minor) {}
  [[nodiscard]] std::optional<SurfaceHit> intersect(const Ray& ray, double t_min,
                                                    double t_max) const override;
  [[nodiscard]] Bounds bounds() const override;
  // k1 = 1/r around the tube, k2 = cos(v) / (R + r cos(v)) along the ring (v the angle from
  // the outer equator): negative on the inner half, zero on the top and bottom circles.
  [[nodiscard]] std::optional<core::Curvature> curvature(const Vec3& p) const override;
  [[nodiscard]] double distance(const Vec3& p) const;
  [[nodiscard]] Vec3 normal(const Vec3& p) const;
  [[nodiscard]] std::optional<ShaderForm> shader_form() const override {
    ShaderForm f;
    f.kind = ShaderForm::Kind::Torus;
    f.params[0] = glm::dvec4(major_, minor_, 0, 0);
    return f;
  }

 private:
  double major_, minor_;
};

}  // namespace cs::geom
