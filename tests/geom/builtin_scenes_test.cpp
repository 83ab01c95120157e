#include <cs/geom/builtin_scenes.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::geom {
namespace {

TEST(BuiltinScenes, EveryNameBuildsAndFramesItsGeometry) {
  for (const std::string& name : builtin_scene_names()) {
    const auto s = builtin_scene(name);
    ASSERT_TRUE(s) << name;
    EXPECT_FALSE(s->surfaces.empty()) << name;
    EXPECT_EQ(validate(s->camera), "") << name;
    // Most of a coarse grid of pixels sees the object (the torus's hole may sit in the middle).
    int hits = 0;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const Ray r = primary_ray(s->camera, camera_frame(s->camera), 8, 8, x + 0.5, y + 0.5);
        for (const auto& surface : s->surfaces) hits += surface->intersect(r, 0, INFINITY).has_value();
      }
    EXPECT_GE(hits, 12) << name;
  }
  EXPECT_FALSE(builtin_scene("teapot"));
}

// Second derivative of the profile from both sides of x.
std::pair<double, double> curvature_jump(Profile1D (*f)(double), double x) {
  return {f(x - 1e-7).d2z, f(x + 1e-7).d2z};
}

TEST(BlendScene, G1HalfHasCurvatureJumpsG2HalfHasNone) {
  for (double x : {-0.5, 0.0, 0.5}) {
    const auto [l1, r1] = curvature_jump(blend_profile_g1, x);
    EXPECT_GT(std::abs(l1 - r1), 1.0) << "G1 profile must jump in curvature at " << x;
    const auto [l2, r2] = curvature_jump(blend_profile_g2, x);
    EXPECT_LT(std::abs(l2 - r2), 1e-4) << "G2 profile must be curvature-continuous at " << x;
  }
  // Both are G1: height and slope continuous everywhere, meeting the planes tangentially.
  for (auto f : {blend_profile_g1, blend_profile_g2})
    for (double x : {-0.5, 0.0, 0.5}) {
      EXPECT_NEAR(f(x - 1e-9).z, f(x + 1e-9).z, 1e-8);
      EXPECT_NEAR(f(x - 1e-9).dz, f(x + 1e-9).dz, 1e-6);
    }
  EXPECT_EQ(blend_profile_g1(-1).z, 0.0);
  EXPECT_EQ(blend_profile_g2(1).z, 0.5);
}

TEST(BlendScene, ProfilesDerivativesAreConsistent) {
  for (auto f : {blend_profile_g1, blend_profile_g2})
    for (double x = -0.45; x < 0.45; x += 0.0137) {
      const double h = 1e-6;
      EXPECT_NEAR((f(x + h).z - f(x - h).z) / (2 * h), f(x).dz, 1e-6) << x;
      EXPECT_NEAR((f(x + h).dz - f(x - h).dz) / (2 * h), f(x).d2z, 1e-4) << x;
    }
}

TEST(HeightfieldScene, GradientMatchesFiniteDifferencesAndAmplitudeDecays) {
  for (double x = -2.9; x < 3; x += 0.31)
    for (double y = -2.9; y < 3; y += 0.37) {
      const double h = 1e-6;
      const HeightSample s = decaying_sinusoid(x, y);
      EXPECT_NEAR((decaying_sinusoid(x + h, y).z - decaying_sinusoid(x - h, y).z) / (2 * h), s.dz_dx, 1e-7);
      EXPECT_NEAR((decaying_sinusoid(x, y + h).z - decaying_sinusoid(x, y - h).z) / (2 * h), s.dz_dy, 1e-7);
    }
  // The envelope: a crest near the centre is higher than one near the border.
  const double crest = std::asin(1.0) / 3.0;  // sin(3x) = 1
  EXPECT_GT(decaying_sinusoid(crest, crest).z, 3 * decaying_sinusoid(crest + 4 * M_PI / 3, crest).z);
}

}  // namespace
}  // namespace cs::geom
