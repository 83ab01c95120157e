#include <cs/core/hatching.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "support/reference_model.h"

namespace cs::core {
namespace {

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> d;
  return glm::normalize(Vec3{d(rng), d(rng), d(rng)});
}
VecN n(const Vec3& v) { return {v.x, v.y, v.z}; }

// A perspective-like configuration: image axes U, X of a camera, V a direction to the eye
// that is not the camera's back vector.
struct View {
  Vec3 up, right, to_viewer;
};
View random_view(std::mt19937& rng) {
  const Vec3 back = random_unit(rng);
  const Vec3 right = glm::normalize(glm::cross(random_unit(rng), back));
  const Vec3 up = glm::cross(back, right);
  const Vec3 v = glm::normalize(back + 0.4 * random_unit(rng));
  return {up, right, v};
}

TEST(Hatching, Eq5EqualsEq4) {
  std::mt19937 rng(11);
  for (int k = 0; k < 2000; ++k) {
    const View view = random_view(rng);
    const Vec3 r = random_unit(rng);
    const auto eq4 = hatch_cosine(n(r), n(view.to_viewer), n(view.up), n(view.right));
    const auto eq5 = hatch_cosine_cross(r, view.to_viewer, view.up);
    const auto eq5_bc = hatch_cosine_3d(r, glm::dot(r, view.to_viewer), view.to_viewer, view.up);
    ASSERT_TRUE(eq4 && eq5 && eq5_bc);
    EXPECT_NEAR(*eq4, *eq5, 1e-9);
    EXPECT_NEAR(*eq5_bc, *eq5, 1e-9);
  }
}

TEST(Hatching, Eq5AgainstCrossProductsWrittenOut) {
  std::mt19937 rng(12);
  for (int k = 0; k < 500; ++k) {
    const View view = random_view(rng);
    const Vec3 r = random_unit(rng);
    using namespace cs::test;
    const V3 v{view.to_viewer.x, view.to_viewer.y, view.to_viewer.z};
    const V3 rr{r.x, r.y, r.z}, u{view.up.x, view.up.y, view.up.z};
    const double expected = ref_dot(ref_unit(ref_cross(v, rr)), ref_unit(ref_cross(v, u)));
    EXPECT_NEAR(*hatch_cosine_3d(r, glm::dot(r, view.to_viewer), view.to_viewer, view.up), expected, 1e-9);
  }
}

TEST(Hatching, Eq4InR4MatchesTheEmbedded3DCase) {
  std::mt19937 rng(13);
  for (int k = 0; k < 500; ++k) {
    const View view = random_view(rng);
    const Vec3 r = random_unit(rng);
    const auto pad = [](const Vec3& a) { return VecN{a.x, a.y, a.z, 0.0}; };
    const auto eq4_r4 = hatch_cosine(pad(r), pad(view.to_viewer), pad(view.up), pad(view.right));
    const auto eq5 = hatch_cosine_cross(r, view.to_viewer, view.up);
    EXPECT_NEAR(*eq4_r4, *eq5, 1e-9);
  }
}

TEST(Hatching, UndefinedAtPerfectAndOppositeReflection) {
  const Vec3 v{0, 0, 1}, u{0, 1, 0};
  EXPECT_FALSE(hatch_cosine_3d(v, 1.0, v, u));
  EXPECT_FALSE(hatch_cosine_3d(-v, -1.0, v, u));
  EXPECT_FALSE(hatch_cosine(n(v), n(v), n(u), VecN{1, 0, 0}));
}

TEST(Hatching, StarShapedAroundPerfectReflection) {
  // Orthographic view down -z: R tilted towards the image's up gives cosine 1, towards the
  // right 0, downwards -1, whatever the tilt.
  const Vec3 v{0, 0, 1}, u{0, 1, 0};
  for (double tilt : {0.01, 0.3, 1.2}) {
    const auto at = [&](double angle) {
      const Vec3 r{std::sin(tilt) * std::sin(angle), std::sin(tilt) * std::cos(angle), std::cos(tilt)};
      return *hatch_cosine_3d(r, r.z, v, u);
    };
    EXPECT_NEAR(at(0), 1.0, 1e-12);
    EXPECT_NEAR(at(kPi / 2), 0.0, 1e-12);
    EXPECT_NEAR(at(kPi), -1.0, 1e-12);
    EXPECT_NEAR(at(0.7), std::cos(0.7), 1e-12);
  }
}

TEST(Hatching, Eq8IsEvenInTheTangent) {
  std::mt19937 rng(14);
  for (int k = 0; k < 500; ++k) {
    const View view = random_view(rng);
    const Vec3 t = random_unit(rng);
    const double plus = *curve_hatch_cosine(t, view.to_viewer, view.up);
    EXPECT_NEAR(plus, *curve_hatch_cosine(-t, view.to_viewer, view.up), 1e-12);
    EXPECT_NEAR(plus, std::abs(*hatch_cosine_cross(t, view.to_viewer, view.up)), 1e-12);
  }
}

TEST(HatchFade, ZeroAtPerfectAndOppositeReflectionOneBetween) {
  MappingFunction g;
  g.profile = {ProfileKind::Hat, radians(3)};
  g.spacing = radians(10);  // imax = 18: the last maximum sits at pi
  EXPECT_EQ(hatch_fade(g, 0.0), 0.0);
  EXPECT_EQ(hatch_fade(g, kPi), 0.0);
  EXPECT_NEAR(hatch_fade(g, radians(1.5)), 0.5, 1e-12);  // halfway down the first hat
  EXPECT_EQ(hatch_fade(g, radians(10)), 1.0);  // middle maxima do not fade
  EXPECT_EQ(hatch_fade(g, radians(90)), 1.0);
}

}  // namespace
}  // namespace cs::core
