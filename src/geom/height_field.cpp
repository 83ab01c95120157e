#include "cs/geom/height_field.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {

constexpr int kMaxSteps = 20000;
constexpr double kPolishBelow = 1e-7;  // |F| at which Newton takes over
constexpr int kNewtonSteps = 4;
// The slope bound is an estimate from samples; a margin keeps the steps safe between them.
constexpr double kSlopeMargin = 1.25;

HeightField::HeightField(HeightFunction f, double x0, double x1, double y0, double y1, double z_lo,
                         double z_hi, double max_slope)
    : f_(std::move(f)), bounds_{Vec3{x0, y0, z_lo}, Vec3{x1, y1, z_hi}},
      max_slope_(max_slope * kSlopeMargin) {}

void HeightField::set_shader_form(ShaderForm form) {
  form.params[2] = glm::dvec4(bounds_.lo, max_slope_);
  form.params[3] = glm::dvec4(bounds_.hi, 0);
  form_ = form;
}

double sampled_max_slope(const HeightFunction& f, double x0, double x1, double y0, double y1, int n) {
  double m = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const HeightSample s = f(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n);
      m = std::max(m, std::hypot(s.dz_dx, s.dz_dy));
    }
  return m;
}

std::optional<SurfaceHit> HeightField::intersect(const Ray& ray, double t_min, double t_max) const {
  double t0 = t_min, t1 = t_max;
  if (!clip_to_bounds(ray, bounds_, t0, t1)) return std::nullopt;
  const Vec3& d = ray.direction;
  const double lipschitz = std::abs(d.z) + max_slope_ * std::hypot(d.x, d.y);
  const auto F = [&](double t, HeightSample& s) {
    const Vec3 p = ray.at(t);
    s = f_(p.x, p.y);
    return p.z - s.z;
  };
  HeightSample s;
  double t = t0;
  for (int i = 0; i < kMaxSteps && t <= t1; ++i) {
    const double value = F(t, s);
    if (std::abs(value) < kPolishBelow) {
      for (int k = 0; k < kNewtonSteps; ++k) {
        const double slope = d.z - (s.dz_dx * d.x + s.dz_dy * d.y);
        if (std::abs(slope) < 1e-12) break;
        t -= F(t, s) / slope;
      }
      const Vec3 p = ray.at(t);
      if (t <= t_min || p.x < bounds_.lo.x || p.x > bounds_.hi.x || p.y < bounds_.lo.y ||
          p.y > bounds_.hi.y)
        return std::nullopt;
      s = f_(p.x, p.y);
      return SurfaceHit{t, glm::normalize(Vec3{-s.dz_dx, -s.dz_dy, 1.0})};
    }
    t += std::abs(value) / lipschitz;
  }
  return std::nullopt;
}

std::optional<core::Curvature> HeightField::curvature(const Vec3& p) const {
  const HeightSample h = f_(p.x, p.y);
  // The Monge patch (x, y, f(x, y)), normal up as intersect() reports it.
  const Vec3 n = glm::normalize(Vec3{-h.dz_dx, -h.dz_dy, 1});
  return core::curvature_from_derivatives({1, 0, h.dz_dx}, {0, 1, h.dz_dy}, {0, 0, h.d2z_dxx}, {0, 0, h.d2z_dxy},
                                          {0, 0, h.d2z_dyy}, n);
}

}  // namespace cs::geom
