#include <cs/core/presets.h>
#include <cs/core/reflection_lines.h>
#include <cs/core/shading_model.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace cs::core {
namespace {

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> d;
  return glm::normalize(Vec3{d(rng), d(rng), d(rng)});
}

// A random view V, an image up U normal to it, and a normal N facing the viewer.
struct View {
  Vec3 v, u, n;
};
View random_view(std::mt19937& rng) {
  const Vec3 v = random_unit(rng);
  Vec3 u = random_unit(rng);
  u = glm::normalize(u - glm::dot(u, v) * v);
  Vec3 n = random_unit(rng);
  if (glm::dot(n, v) < 0) n = -n;
  return {v, u, n};
}

TEST(ReflectionLines, AreTheAngleOfTheReflectedViewRayAboutTheTubeAxis) {
  // Independent evaluation: glm::reflect gives the reflected view ray, atan2 its angle in
  // the plane perpendicular to the tube axis (the image's right), measured from up.
  std::mt19937 rng(7);
  for (int k = 0; k < 2000; ++k) {
    const auto [v, u, n] = random_view(rng);
    const Vec3 r = glm::reflect(-v, n), right = glm::cross(u, v), across = glm::cross(right, u);
    const double angle = std::atan2(glm::dot(r, across), glm::dot(r, u));
    const auto c = reflection_line_cosine(n, v, u, false);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(*c, std::cos(angle), 1e-9);
  }
}

TEST(ReflectionLines, AMirrorTurnedAboutTheTubesMovesTheStripesTwiceAsFar) {
  // V = +z, up = +y, tubes along +x: a mirror turned by theta about x reflects the view
  // ray to angle pi/2 - 2 theta from up, so stripes of spacing s are theta = s/2 apart.
  const Vec3 v{0, 0, 1}, u{0, 1, 0};
  for (double theta = -0.7; theta <= 0.7; theta += 0.05) {
    const Vec3 n{0, std::sin(theta), std::cos(theta)};
    EXPECT_NEAR(std::acos(*reflection_line_cosine(n, v, u, false)), std::abs(kPi / 2 - 2 * theta), 1e-9);
  }
  // Turning the mirror about the tube axis's own direction (tilting along x) changes the
  // tube it shows only through the part of R_v across the axis: at theta = 0 it stays pi/2.
  for (double phi = -0.6; phi <= 0.6; phi += 0.1) {
    const Vec3 n{std::sin(phi), 0, std::cos(phi)};
    EXPECT_NEAR(std::acos(*reflection_line_cosine(n, v, u, false)), kPi / 2, 1e-9);
  }
}

TEST(ReflectionLines, VerticalTubesAreHorizontalOnesWithUpAndRightSwapped) {
  std::mt19937 rng(8);
  for (int k = 0; k < 500; ++k) {
    const auto [v, u, n] = random_view(rng);
    const Vec3 right = glm::cross(u, v);
    EXPECT_NEAR(*reflection_line_cosine(n, v, u, true), *reflection_line_cosine(n, v, right, false), 1e-9);
  }
  // And they differ from horizontal ones in general.
  const Vec3 n = glm::normalize(Vec3{0.3, 0.5, 1});
  EXPECT_GT(std::abs(*reflection_line_cosine(n, {0, 0, 1}, {0, 1, 0}, true) -
                     *reflection_line_cosine(n, {0, 0, 1}, {0, 1, 0}, false)),
            0.1);
}

TEST(ReflectionLines, UndefinedOnlyWhereTheReflectedRayRunsAlongTheTubes) {
  const Vec3 v{0, 0, 1}, u{0, 1, 0};
  const Vec3 n = glm::normalize(Vec3{1, 0, 1});  // reflects V to +x, along the tubes
  EXPECT_FALSE(reflection_line_cosine(n, v, u, false).has_value());
  EXPECT_TRUE(reflection_line_cosine(n, v, u, true).has_value());
}

TEST(ReflectionLines, ACurveShowsTheLinesOfItsNormalTowardsTheViewer) {
  std::mt19937 rng(9);
  const Vec3 u{0, 1, 0};
  for (int k = 0; k < 200; ++k) {
    const Vec3 t = random_unit(rng), v = glm::normalize(Vec3{0.2, -0.1, 1});
    const Vec3 n = glm::normalize(v - glm::dot(v, t) * t);
    EXPECT_NEAR(*curve_reflection_line_cosine(t, v, u, false), *reflection_line_cosine(n, v, u, false), 1e-12);
  }
  EXPECT_FALSE(curve_reflection_line_cosine({0, 0, 1}, {0, 0, 1}, u, false).has_value());
}

TEST(ZebraPattern, EqualBlackAndWhiteStripesIndependentOfTheLight) {
  // The zebra preset over a cylinder-like sweep of normals about the tube axis: the stripes
  // are half white, half black, evenly spaced (s/2 apart in the normal's angle), and moving
  // the light changes nothing (there is no base illumination).
  const ShadingModel model(*preset("zebra"), Eval::Direct);
  const double spacing = model.params().cycle.g.spacing;
  const Vec3 v{0, 0, 1}, u{0, 1, 0};
  int white = 0, samples = 0;
  std::vector<double> rising;  // thetas where black turns white
  double previous = -1;
  for (double theta = 0.05; theta < 0.75; theta += 1e-4) {
    const Vec3 n{0, std::sin(theta), std::cos(theta)};
    const double a = model.shade({n, glm::normalize(Vec3{1, 1, 1}), v, u}).colour.r;
    const double b = model.shade({n, glm::normalize(Vec3{-1, 0.2, 1}), v, u}).colour.r;
    EXPECT_EQ(a, b);
    EXPECT_TRUE(a == 0.0 || a == 1.0) << a;
    white += a == 1.0, ++samples;
    if (previous == 0.0 && a == 1.0) rising.push_back(theta);
    previous = a;
  }
  EXPECT_NEAR(static_cast<double>(white) / samples, 0.5, 0.02);
  ASSERT_GE(rising.size(), 6u);
  for (std::size_t i = 1; i < rising.size(); ++i) EXPECT_NEAR(rising[i] - rising[i - 1], spacing / 2, 2e-4);
}

TEST(ZebraPattern, DiffersFromCycleShadingAndHasNoHatching) {
  ShadingParams p = *preset("default");
  p.pattern = Pattern::Zebra;
  const ShadingModel zebra(p, Eval::Direct);
  p.pattern = Pattern::Cycle;
  const ShadingModel cycle(p, Eval::Direct);
  const SurfacePoint point{glm::normalize(Vec3{0.2, 0.4, 1}), glm::normalize(Vec3{1, 1, 1}), {0, 0, 1}, {0, 1, 0}};
  const PatternArguments z = zebra.arguments(point), c = cycle.arguments(point);
  EXPECT_FALSE(z.hatch_defined);
  EXPECT_GT(std::abs(z.cycle - c.cycle), 0.1);
  EXPECT_NEAR(z.cycle, std::acos(*reflection_line_cosine(point.normal, point.to_viewer, point.up, false)), 1e-12);
  EXPECT_EQ(z.r_dot_v, c.r_dot_v);  // alpha (an AOV) stays the light's
}

// The default preset with another pattern.
ShadingModel model_of(Pattern pattern) {
  ShadingParams p = *preset("default");
  p.pattern = pattern;
  return ShadingModel(p, Eval::Direct);
}

TEST(HighlightLines, AreTheNormalsAngleAboutTheTubeAxisWhateverTheViewerSees) {
  // Independent evaluation: atan2 of the normal itself (not its reflection) in the plane
  // perpendicular to the tube axis, from up; the light plays no part, and the view only
  // through the frame (right = U x V).
  std::mt19937 rng(11);
  const ShadingModel model = model_of(Pattern::HighlightLines);
  for (int k = 0; k < 500; ++k) {
    const auto [v, u, n] = random_view(rng);
    const Vec3 right = glm::cross(u, v), across = glm::cross(right, u);
    const double angle = std::atan2(std::abs(glm::dot(n, across)), glm::dot(n, u));
    const auto c = tube_angle_cosine(n, v, u, false);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(*c, std::cos(angle), 1e-9);
    // The cycle argument is that angle (arccos on), for any light.
    const PatternArguments a = model.arguments({n, random_unit(rng), v, u});
    const PatternArguments b = model.arguments({n, random_unit(rng), v, u});
    EXPECT_NEAR(a.cycle, angle, 1e-9);
    EXPECT_EQ(a.cycle, b.cycle);
    EXPECT_FALSE(a.hatch_defined);
  }
}

TEST(Isophotes, AreTheArccosOfNdotLWhateverTheViewer) {
  std::mt19937 rng(12);
  const ShadingModel model = model_of(Pattern::Isophotes);
  for (int k = 0; k < 500; ++k) {
    const Vec3 n = random_unit(rng), l = random_unit(rng);
    const Vec3 v1 = random_unit(rng), v2 = random_unit(rng);
    const PatternArguments a = model.arguments({n, l, v1, {0, 0, 1}});
    EXPECT_NEAR(a.cycle, std::acos(glm::dot(n, l)), 1e-9);
    EXPECT_EQ(a.cycle, model.arguments({n, l, v2, {0, 1, 0}}).cycle);
  }
  // A curve's isophotes: the illuminated line's diffuse term sqrt(1 - (L.T)^2).
  const Vec3 t = glm::normalize(Vec3{1, 2, 0.5}), l = glm::normalize(Vec3{0.3, -0.2, 1});
  const double lt = glm::dot(l, t);
  EXPECT_NEAR(model.curve_arguments({t, l, {0, 0, 1}, {0, 1, 0}}).cycle, std::acos(std::sqrt(1 - lt * lt)), 1e-9);
}

}  // namespace
}  // namespace cs::core
