// The analysis maps' colour range (percentiles as numpy computes them) and colours.
#include <cs/core/analysis.h>
#include <cs/core/colour_map.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace cs::core {
namespace {

TEST(Analysis, AutomaticRangeIsThePercentilesIgnoringNonFiniteValues) {
  AnalysisParams p;
  p.kind = AnalysisKind::Curvature;
  p.quantity = CurvatureQuantity::Radius;  // unsigned: the percentiles as they are
  std::vector<double> v;
  for (int i = 0; i <= 100; ++i) v.push_back(i);
  v.push_back(NAN);
  v.push_back(std::numeric_limits<double>::infinity());
  // numpy.percentile(range(101), [2, 98]) = [2, 98]
  auto [lo, hi] = automatic_range(v, p);
  EXPECT_DOUBLE_EQ(lo, 2.0);
  EXPECT_DOUBLE_EQ(hi, 98.0);
  // numpy.percentile([0, 10, 20, 30], [2, 98]) = [0.6, 29.4] (between order statistics)
  std::tie(lo, hi) = automatic_range({30, 0, 20, 10}, p);
  EXPECT_NEAR(lo, 0.6, 1e-12);
  EXPECT_NEAR(hi, 29.4, 1e-12);
  // One sharp fillet (a few huge values) does not stretch the range.
  std::vector<double> part(1000, 0.1);
  for (int i = 0; i < 10; ++i) part[static_cast<std::size_t>(i)] = 1000;
  std::tie(lo, hi) = automatic_range(part, p);
  EXPECT_LT(hi, 1.0);
}

TEST(Analysis, SignedRangesAreSymmetricAndConstantOnesWidened) {
  AnalysisParams p;
  p.kind = AnalysisKind::Curvature;
  p.quantity = CurvatureQuantity::Mean;
  std::vector<double> v;
  for (int i = 0; i <= 100; ++i) v.push_back(i - 20);  // -20 .. 80
  auto [lo, hi] = automatic_range(v, p);
  EXPECT_DOUBLE_EQ(lo, -78.0);
  EXPECT_DOUBLE_EQ(hi, 78.0);
  std::tie(lo, hi) = automatic_range(std::vector<double>(50, 0.0), p);  // a plane
  EXPECT_LT(lo, 0.0);
  EXPECT_GT(hi, 0.0);
  p.quantity = CurvatureQuantity::ShapeIndex;  // an absolute scale
  EXPECT_EQ(automatic_range({0.1, 0.2, 0.3}, p), (std::pair{-1.0, 1.0}));
  p.quantity = CurvatureQuantity::Radius;
  std::tie(lo, hi) = automatic_range(std::vector<double>(50, 4.0), p);  // a sphere's radius
  EXPECT_DOUBLE_EQ(lo, 2.0);
  EXPECT_DOUBLE_EQ(hi, 6.0);
}

TEST(Analysis, ColoursComeFromTheMapsAndTheDraftClasses) {
  AnalysisParams p;
  p.kind = AnalysisKind::Curvature;
  const ColourMap cw = *ColourMap::named("cool-warm"), vir = *ColourMap::named("viridis");
  const auto same = [](const Rgb& a, const Rgb& b) { return glm::distance(a, b) < 1e-12; };
  EXPECT_TRUE(same(analysis_colour(0.0, {-2, 2}, p), cw.at(0.5)));  // flat is neutral
  EXPECT_TRUE(same(analysis_colour(1.0, {-2, 2}, p), cw.at(0.75)));
  EXPECT_TRUE(same(analysis_colour(-9.0, {-2, 2}, p), cw.at(0.0)));  // clamped
  EXPECT_TRUE(same(analysis_colour(NAN, {-2, 2}, p), kNoValue));
  p.quantity = CurvatureQuantity::Radius;
  EXPECT_TRUE(same(analysis_colour(3.0, {2, 6}, p), vir.at(0.25)));
  EXPECT_TRUE(same(analysis_colour(INFINITY, {2, 6}, p), vir.at(1.0)));  // flat: the largest radius
  p.kind = AnalysisKind::Draft;
  EXPECT_TRUE(same(analysis_colour(radians(10), {0, 1}, p), draft_colour(DraftClass::Positive)));
  EXPECT_TRUE(same(analysis_colour(radians(-10), {0, 1}, p), draft_colour(DraftClass::Negative)));
  EXPECT_TRUE(same(analysis_colour(radians(1), {0, 1}, p), draft_colour(DraftClass::InBetween)));
  EXPECT_TRUE(same(analysis_colour(0.0, {0, 1}, p), draft_colour(DraftClass::Vertical)));
  // The four classes are told apart.
  for (auto a : {DraftClass::Positive, DraftClass::Negative, DraftClass::InBetween})
    for (auto b : {DraftClass::Negative, DraftClass::InBetween, DraftClass::Vertical})
      if (a != b) {
        EXPECT_GT(glm::distance(draft_colour(a), draft_colour(b)), 0.3);
      }
}

TEST(Analysis, BadParametersAreNamed) {
  AnalysisParams p;
  p.kind = AnalysisKind::Draft;
  EXPECT_EQ(validate(p), "");
  p.pull = Vec3{0};
  EXPECT_NE(validate(p).find("--pull"), std::string::npos);
  p.pull.reset();
  p.draft_angle = radians(90);
  EXPECT_NE(validate(p).find("--draft-angle"), std::string::npos);
  p.draft_angle = radians(3);
  p.range = std::pair{2.0, 1.0};
  EXPECT_NE(validate(p).find("--range"), std::string::npos);
  p.range.reset();
  p.percentile_lo = 50, p.percentile_hi = 40;
  EXPECT_NE(validate(p).find("--percentiles"), std::string::npos);
}

}  // namespace
}  // namespace cs::core
