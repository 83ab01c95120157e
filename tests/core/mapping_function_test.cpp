#include <cs/core/mapping_function.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/reference_model.h"

namespace cs::core {
namespace {

MappingFunction make(ProfileKind kind, double spacing_deg, double width_deg) {
  MappingFunction g;
  g.profile = {kind, radians(width_deg)};
  g.spacing = radians(spacing_deg);
  return g;
}

TEST(MappingFunction, DefaultImaxCoversZeroToPi) {
  EXPECT_EQ(make(ProfileKind::Gauss, 10, 1).last_index(), 18);  // 0, 10, ..., 180 degrees
  EXPECT_EQ(make(ProfileKind::Gauss, 7, 1).last_index(), 25);   // floor(180 / 7)
  MappingFunction g = make(ProfileKind::Gauss, 10, 1);
  g.imax = 3;
  EXPECT_EQ(g.last_index(), 3);
}

TEST(MappingFunction, Eq3MatchesNaiveSumForEveryProfile) {
  for (ProfileKind k : {ProfileKind::Hat, ProfileKind::Box, ProfileKind::Gauss, ProfileKind::Ramp})
    for (double spacing : {3.0, 10.0, 25.0})
      for (double width : {0.5, 2.0, 9.0}) {
        MappingFunction g = make(k, spacing, width);
        g.weights = {1.0, 0.5, 2.0};
        for (double a = 0; a <= kPi; a += 0.0011)
          ASSERT_NEAR(evaluate(g, a).sum, test::ref_mapping(g, a), 1e-10)
              << to_string(k) << " spacing " << spacing << " width " << width << " alpha " << a;
      }
}

TEST(MappingFunction, ImaxLimitsTheMaxima) {
  MappingFunction g = make(ProfileKind::Hat, 10, 2);
  g.imax = 2;
  EXPECT_NEAR(evaluate(g, radians(20)).sum, 1.0, 1e-12);
  EXPECT_EQ(evaluate(g, radians(30)).sum, 0.0);
}

TEST(MappingFunction, MaximaSitAtMultiplesOfSpacing) {
  const MappingFunction g = make(ProfileKind::Hat, 12, 3);
  for (int i = 0; i <= g.last_index(); ++i) {
    EXPECT_NEAR(evaluate(g, i * g.spacing).sum, 1.0, 1e-12) << i;
    EXPECT_NEAR(evaluate(g, (i + 0.5) * g.spacing).sum, 0.0, 1e-12) << i;
  }
}

TEST(MappingFunction, ColoursCycleAndGapFillsBetweenMaxima) {
  MappingFunction g = make(ProfileKind::Box, 10, 2);
  g.colours = {Rgb{1, 0, 0}, Rgb{0, 1, 0}, Rgb{0, 0, 1}};
  g.gap = Rgb{0.5};
  EXPECT_EQ(evaluate(g, radians(0)).rgb, (Rgb{1, 0, 0}));
  EXPECT_EQ(evaluate(g, radians(10)).rgb, (Rgb{0, 1, 0}));
  EXPECT_EQ(evaluate(g, radians(20)).rgb, (Rgb{0, 0, 1}));
  EXPECT_EQ(evaluate(g, radians(30)).rgb, (Rgb{1, 0, 0}));
  EXPECT_EQ(evaluate(g, radians(5)).rgb, Rgb{0.5});
  // The raw sum ignores colours.
  EXPECT_EQ(evaluate(g, radians(20)).sum, 1.0);
}

TEST(MappingFunction, PerIndexWeightsScaleEachMaximum) {
  MappingFunction g = make(ProfileKind::Hat, 10, 2);
  g.weights = {1.0, 0.25};
  EXPECT_NEAR(evaluate(g, radians(0)).sum, 1.0, 1e-12);
  EXPECT_NEAR(evaluate(g, radians(10)).sum, 0.25, 1e-12);
  EXPECT_NEAR(evaluate(g, radians(20)).sum, 1.0, 1e-12);
}

TEST(MappingFunction, HierarchyLevelDoublesSpacingAndKeepsSurvivingColours) {
  MappingFunction g = make(ProfileKind::Hat, 10, 2);
  g.colours = {Rgb{1, 0, 0}, Rgb{0, 1, 0}, Rgb{0, 0, 1}};
  const MappingFunction h = hierarchy_level(g, 1, radians(4));
  EXPECT_DOUBLE_EQ(h.spacing, radians(20));
  EXPECT_EQ(h.last_index(), 9);
  // Maximum 1 of level 1 is maximum 2 of level 0 (blue); maximum 3 is level-0 index 6 (red).
  EXPECT_EQ(evaluate(h, radians(20)).rgb, (Rgb{0, 0, 1}));
  EXPECT_EQ(evaluate(h, radians(60)).rgb, (Rgb{1, 0, 0}));
  // evaluate_at_level at an integer level is that level at width w0 * 2^l.
  for (double a = 0; a < kPi; a += 0.01)
    EXPECT_NEAR(evaluate_at_level(g, a, 1.0).sum, evaluate(h, a).sum, 1e-12) << a;
}

TEST(MappingFunction, MaxLevelIsFirstLevelWithOneMaximumInRange) {
  EXPECT_EQ(max_level(make(ProfileKind::Gauss, 10, 1)), 5);  // 10 * 2^5 = 320 >= 180 > 160
  EXPECT_EQ(max_level(make(ProfileKind::Gauss, 45, 1)), 2);
}

}  // namespace
}  // namespace cs::core
