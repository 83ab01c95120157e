#include "cs/core/illumination.h"

#include <cmath>

namespace cs::core {

Rgb phong_diffuse(const PhongParams& p, double n_dot_l) {
  return (p.ka + p.kd * std::max(0.0, n_dot_l)) * p.colour;
}

double phong_specular(const PhongParams& p, double n_dot_l, double r_dot_v) {
  if (n_dot_l <= 0.0 || r_dot_v <= 0.0) return 0.0;
  return p.ks * std::pow(r_dot_v, p.ns);
}

Rgb cool_warm(const CoolWarmParams& p, double n_dot_l) {
  const Rgb k_cool = p.cool + p.a * p.object;
  const Rgb k_warm = p.warm + p.b * p.object;
  const double t = 0.5 * (1.0 + std::clamp(n_dot_l, -1.0, 1.0));
  return t * k_warm + (1.0 - t) * k_cool;
}

double lambert_weight(double wt, double n_dot_l) {
  return wt * std::max(0.0, n_dot_l) + (1.0 - wt);
}

}  // namespace cs::core
