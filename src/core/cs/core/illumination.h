#pragma once
// Ordinary illumination under the patterns (spec sections 1 and 3).
#include "cs/core/math.h"

namespace cs::core {

// Phong: ambient + diffuse + specular, one-sided (0 where the surface faces away from L).
struct PhongParams {
  double ka = 0.1;   // ambient
  double kd = 0.65;  // diffuse
  double ks = 0.35;  // specular (highlights)
  double ns = 40;    // specular exponent
  Rgb colour{1.0};   // surface colour (ambient and diffuse)

  bool operator==(const PhongParams&) const = default;
};

// Cool/warm shading (Gooch et al. 1998): k_cool = cool + a * object, k_warm = warm + b * object,
// blended by (1 + L.N) / 2, so it is two-sided and never black.
struct CoolWarmParams {
  Rgb cool{0.0, 0.0, 0.55};
  Rgb warm{0.45, 0.45, 0.0};
  Rgb object{0.55, 0.55, 0.55};
  double a = 0.25;
  double b = 0.5;

  bool operator==(const CoolWarmParams&) const = default;
};

// ka C + kd max(0, N.L) C.
[[nodiscard]] Rgb phong_diffuse(const PhongParams& p, double n_dot_l);
// ks max(0, R.V)^ns where N.L > 0, else 0 (white).
[[nodiscard]] double phong_specular(const PhongParams& p, double n_dot_l, double r_dot_v);
[[nodiscard]] Rgb cool_warm(const CoolWarmParams& p, double n_dot_l);
// The Lambert modulation of the cycle term: w(d) = wt d + (1 - wt), d = max(0, L.N).
[[nodiscard]] double lambert_weight(double wt, double n_dot_l);

}  // namespace cs::core
