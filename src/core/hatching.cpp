#include "cs/core/hatching.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::core {

constexpr double kDegenerate = 1e-12;

std::optional<double> hatch_cosine(const VecN& reflection, const VecN& to_viewer, const VecN& up,
                                   const VecN& right) {
  const std::size_t n = to_viewer.size();
  const auto normal_to_v = [&](const VecN& a) {
    const double c = dot(a, to_viewer);
    VecN out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = a[i] - c * to_viewer[i];
    return out;
  };
  const auto normalized = [](VecN a) -> std::optional<VecN> {
    const double len = norm(a);
    if (len < kDegenerate) return std::nullopt;
    for (double& x : a) x /= len;
    return a;
  };
  const auto u = normalized(normal_to_v(up));
  if (!u) return std::nullopt;
  VecN x = normal_to_v(right);
  const double xu = dot(x, *u);
  for (std::size_t i = 0; i < n; ++i) x[i] -= xu * (*u)[i];
  const auto xn = normalized(x);
  if (!xn) return std::nullopt;
  const double ru = dot(reflection, *u);
  const double rx = dot(reflection, *xn);
  const double len = std::sqrt(ru * ru + rx * rx);
  if (len < kDegenerate) return std::nullopt;
  return ru / len;
}

std::optional<double> hatch_cosine_3d(const Vec3& reflection, double r_dot_v, const Vec3& to_viewer,
                                      const Vec3& up) {
  const double v_dot_u = glm::dot(to_viewer, up);
  const double denom = std::sqrt(std::max(0.0, 1.0 - r_dot_v * r_dot_v)) *
                       std::sqrt(std::max(0.0, 1.0 - v_dot_u * v_dot_u));
  if (denom < kDegenerate) return std::nullopt;
  const double c = (glm::dot(reflection, up) - v_dot_u * r_dot_v) / denom;
  return std::clamp(c, -1.0, 1.0);
}

std::optional<double> hatch_cosine_cross(const Vec3& reflection, const Vec3& to_viewer,
                                         const Vec3& up) {
  const Vec3 a = glm::cross(to_viewer, reflection);
  const Vec3 b = glm::cross(to_viewer, up);
  const double la = glm::length(a), lb = glm::length(b);
  if (la < kDegenerate || lb < kDegenerate) return std::nullopt;
  return std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0);
}

std::optional<double> curve_hatch_cosine(const Vec3& tangent, const Vec3& to_viewer, const Vec3& up) {
  const auto c = hatch_cosine_cross(tangent, to_viewer, up);
  if (!c) return std::nullopt;
  return std::abs(*c);
}

double hatch_fade(const MappingFunction& g_c, double alpha) {
  const double ends = g_c.profile(alpha) + g_c.profile(alpha - g_c.last_index() * g_c.spacing);
  return 1.0 - clamp01(ends);
}

}  // namespace cs::core
