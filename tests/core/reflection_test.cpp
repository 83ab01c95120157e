#include <cs/core/reflection.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace cs::core {
namespace {

VecN random_unit(std::mt19937& rng, std::size_t n) {
  std::normal_distribution<double> d;
  VecN v(n);
  for (double& x : v) x = d(rng);
  const double len = norm(v);
  for (double& x : v) x /= len;
  return v;
}

Vec3 to3(const VecN& v) { return {v[0], v[1], v[2]}; }
VecN from3(const Vec3& v) { return {v.x, v.y, v.z}; }

TEST(MirrorReflection, KeepsAngleToNormalAndLiesInPlaneOfLAndN) {
  std::mt19937 rng(1);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 n = to3(random_unit(rng, 3)), l = to3(random_unit(rng, 3));
    const Vec3 r = mirror_reflection(n, l);
    EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(r, n), glm::dot(l, n), 1e-12);
    EXPECT_NEAR(glm::dot(glm::cross(l, n), r), 0.0, 1e-12);  // coplanar with L and N
    // The tangential part flips: R - (R.N)N = -(L - (L.N)N).
    const Vec3 rt = r - glm::dot(r, n) * n, lt = l - glm::dot(l, n) * n;
    EXPECT_NEAR(glm::length(rt + lt), 0.0, 1e-12);
  }
}

TEST(ManifoldReflection, Eq6IsMirrorReflectionForSurfacesFacingLightAndViewer) {
  std::mt19937 rng(2);
  int checked = 0;
  while (checked < 1000) {
    const VecN n = random_unit(rng, 3), l = random_unit(rng, 3), v = random_unit(rng, 3);
    if (dot(n, l) < 0 || dot(n, v) < 0) continue;
    // Two tangents, deliberately neither unit nor orthogonal.
    const Vec3 a = glm::cross(to3(n), to3(random_unit(rng, 3)));
    const Vec3 b = glm::cross(to3(n), a) + 0.3 * a;
    const std::vector<VecN> tangents{from3(2.0 * a), from3(b)};
    const Vec3 r = to3(manifold_reflection(tangents, l, v));
    const Vec3 mirror = mirror_reflection(to3(n), to3(l));
    EXPECT_NEAR(glm::length(r - mirror), 0.0, 1e-9);
    ++checked;
  }
}

TEST(ManifoldReflection, Eq7IsEq6ForCurvesInR3) {
  std::mt19937 rng(3);
  for (int k = 0; k < 1000; ++k) {
    const VecN t = random_unit(rng, 3), l = random_unit(rng, 3), v = random_unit(rng, 3);
    const std::vector<VecN> tangents{t};
    const double eq6 = dot(manifold_reflection(tangents, l, v), v);
    EXPECT_NEAR(curve_reflection_cosine(to3(t), to3(l), to3(v)), eq6, 1e-12);
    // The sign of the tangent does not matter.
    EXPECT_NEAR(curve_reflection_cosine(-to3(t), to3(l), to3(v)), eq6, 1e-12);
  }
}

// The part of `a` normal to span(tangents), by Gram-Schmidt written out here.
VecN normal_part(const std::vector<VecN>& tangents, const VecN& a) {
  std::vector<VecN> basis;
  for (const VecN& t : tangents) {
    VecN b = t;
    for (const VecN& e : basis) {
      const double c = dot(b, e);
      for (std::size_t i = 0; i < b.size(); ++i) b[i] -= c * e[i];
    }
    const double len = norm(b);
    for (double& x : b) x /= len;
    basis.push_back(b);
  }
  VecN out = a;
  for (const VecN& e : basis) {
    const double c = dot(a, e);
    for (std::size_t i = 0; i < a.size(); ++i) out[i] -= c * e[i];
  }
  return out;
}

TEST(ManifoldReflection, Eq6InR4HasTheDefiningProperties) {
  std::mt19937 rng(4);
  for (std::size_t k = 1; k <= 3; ++k)
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<VecN> tangents;
      for (std::size_t j = 0; j < k; ++j) tangents.push_back(random_unit(rng, 4));
      const VecN l = random_unit(rng, 4), v = random_unit(rng, 4);
      const VecN r = manifold_reflection(tangents, l, v);
      const VecN r_n = normal_part(tangents, r), l_n = normal_part(tangents, l);
      const VecN v_n = normal_part(tangents, v);
      VecN r_t(4), l_t(4);
      for (int i = 0; i < 4; ++i) {
        r_t[i] = r[i] - r_n[i];
        l_t[i] = l[i] - l_n[i];
      }
      // R_T = -L_T, |R_N| = |L_N| (so |R| = 1), and R_N points along V_N.
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(r_t[i], -l_t[i], 1e-9);
      EXPECT_NEAR(norm(r_n), norm(l_n), 1e-9);
      EXPECT_NEAR(norm(r), 1.0, 1e-9);
      EXPECT_NEAR(dot(r_n, v_n), norm(r_n) * norm(v_n), 1e-9);
      // Banks: of all vectors with that tangential part and normal length, R is closest to
      // V. Other normal directions give a smaller R.V.
      for (int other = 0; other < 20; ++other) {
        const VecN q = normal_part(tangents, random_unit(rng, 4));
        VecN candidate(4);
        for (int i = 0; i < 4; ++i) candidate[i] = r_t[i] + norm(l_n) * q[i] / norm(q);
        EXPECT_LE(dot(candidate, v), dot(r, v) + 1e-9);
      }
    }
}

TEST(ManifoldReflection, Eq6InR4IsMirrorReflectionForHypersurfaces) {
  std::mt19937 rng(5);
  int checked = 0;
  while (checked < 300) {
    const VecN n = random_unit(rng, 4), l = random_unit(rng, 4), v = random_unit(rng, 4);
    if (dot(n, l) < 0 || dot(n, v) < 0) continue;
    std::vector<VecN> tangents;
    for (int j = 0; j < 3; ++j) tangents.push_back(normal_part({n}, random_unit(rng, 4)));
    const VecN r = manifold_reflection(tangents, l, v);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], 2 * dot(n, l) * n[i] - l[i], 1e-9);
    ++checked;
  }
}

TEST(ManifoldReflection, ViewerInTangentSpaceGivesNoNormalPart) {
  const std::vector<VecN> tangents{{1, 0, 0}, {0, 1, 0}};
  const VecN l{0.6, 0, 0.8}, v{0, 1, 0};
  const VecN r = manifold_reflection(tangents, l, v);
  EXPECT_NEAR(r[0], -0.6, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
}

}  // namespace
}  // namespace cs::core
