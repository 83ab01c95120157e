#pragma once
#include <functional>
#include <limits>

#include "cs/geom/analytic_surface.h"

namespace cs::geom {

// Height and its gradient at (x, y), and its second derivatives where the function knows
// them (NaN: unknown, the surface then has no curvature).
struct HeightSample {
  double z = 0, dz_dx = 0, dz_dy = 0;
  double d2z_dxx = kUnknown, d2z_dxy = kUnknown, d2z_dyy = kUnknown;
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
};
using HeightFunction = std::function<HeightSample(double x, double y)>;

// The surface z = f(x, y) over [x0, x1] x [y0, y1]. The ray is marched in steps that cannot
// pass the surface (|F| / Lipschitz bound of F(t) = z(t) - f(x(t), y(t))), then polished by
// Newton's method; the normal is the exact one, normalize(-f_x, -f_y, 1).
class HeightField : public AnalyticSurface {
 public:
  // `max_slope` bounds |grad f| over the domain.
  HeightField(HeightFunction f, double x0, double x1, double y0, double y1, double z_lo,
              double z_hi, double max_slope);
  [[nodiscard]] std::optional<SurfaceHit> intersect(const Ray& ray, double t_min,
                                                    double t_max) const override;
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  // From f's second derivatives (nullopt where it gives none).
  [[nodiscard]] std::optional<core::Curvature> curvature(const Vec3& p) const override;
  [[nodiscard]] HeightSample sample(double x, double y) const { return f_(x, y); }
  // Marks f as one a shader knows: `form` holds its kind and params[1]; the box and slope
  // bound (params[2], params[3]) are filled in here.
  void set_shader_form(ShaderForm form);
  [[nodiscard]] std::optional<ShaderForm> shader_form() const override { return form_; }

 private:
  HeightFunction f_;
  Bounds bounds_;
  double max_slope_;
  std::optional<ShaderForm> form_;
};

// Largest |grad f| on an n x n grid over the domain: an estimate for HeightField's bound.
[[nodiscard]] double sampled_max_slope(const HeightFunction& f, double x0, double x1, double y0,
                                       double y1, int n = 512);

}  // namespace cs::geom
