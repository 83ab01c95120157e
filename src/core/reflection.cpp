#include "cs/core/reflection.h"

#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace cs::core {

// Below this length a projected vector counts as zero.
constexpr double kDegenerateLength = 1e-12;

double dot(const VecN& a, const VecN& b) {
  assert(a.size() == b.size());
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

double norm(const VecN& a) { return std::sqrt(dot(a, a)); }

Vec3 mirror_reflection(const Vec3& normal, const Vec3& to_light) {
  return 2.0 * glm::dot(normal, to_light) * normal - to_light;
}

namespace {

// Orthonormal basis of span(tangents) by modified Gram-Schmidt.
std::vector<VecN> orthonormalize(std::span<const VecN> tangents) {
  std::vector<VecN> basis;
  for (const VecN& t : tangents) {
    VecN v = t;
    for (const VecN& b : basis) {
      const double c = dot(v, b);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] -= c * b[i];
    }
    const double len = norm(v);
    if (len < kDegenerateLength) continue;
    for (double& x : v) x /= len;
    basis.push_back(std::move(v));
  }
  return basis;
}

// Tangent part A_T of A.
VecN tangent_part(const std::vector<VecN>& basis, const VecN& a) {
  VecN t(a.size(), 0.0);
  for (const VecN& b : basis) {
    const double c = dot(a, b);
    for (std::size_t i = 0; i < a.size(); ++i) t[i] += c * b[i];
  }
  return t;
}

}  // namespace

VecN manifold_reflection(std::span<const VecN> tangents, const VecN& to_light,
                         const VecN& to_viewer) {
  const std::vector<VecN> basis = orthonormalize(tangents);
  const std::size_t n = to_light.size();
  const VecN l_t = tangent_part(basis, to_light);
  const VecN v_t = tangent_part(basis, to_viewer);
  VecN l_n(n), v_n(n);
  for (std::size_t i = 0; i < n; ++i) {
    l_n[i] = to_light[i] - l_t[i];
    v_n[i] = to_viewer[i] - v_t[i];
  }
  const double l_n_len = norm(l_n);
  const double v_n_len = norm(v_n);
  VecN r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double normal = v_n_len < kDegenerateLength ? 0.0 : l_n_len * v_n[i] / v_n_len;
    r[i] = -l_t[i] + normal;
  }
  return r;
}

double curve_reflection_cosine(const Vec3& tangent, const Vec3& to_light, const Vec3& to_viewer) {
  const double lt = std::clamp(glm::dot(to_light, tangent), -1.0, 1.0);
  const double vt = std::clamp(glm::dot(to_viewer, tangent), -1.0, 1.0);
  return -lt * vt + std::sqrt(1.0 - lt * lt) * std::sqrt(1.0 - vt * vt);
}

}  // namespace cs::core
