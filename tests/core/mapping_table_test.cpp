#include <cs/core/mapping_table.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cs::core {
namespace {

MappingFunction gaussians(double spacing_deg, double width_deg) {
  MappingFunction g;
  g.profile = {ProfileKind::Gauss, radians(width_deg)};
  g.spacing = radians(spacing_deg);
  return g;
}

// Texels are float32: 1e-6 absorbs their rounding of values up to a few units.
constexpr double kFloatStorage = 1e-6;

TEST(MappingTable1D, GaussLookupWithinLinearInterpolationBound) {
  const MappingFunction g = gaussians(10, 1.5);
  const int n = recommended_samples(g);
  const MappingTable1D t(g, n);
  const double h = kPi / (n - 1);
  // Linear interpolation errs by at most h^2/8 max|g''|; |p''| <= 1/w^2 and at most two
  // neighbouring maxima contribute noticeably.
  const double bound = h * h / 8 * 2 / (g.profile.width * g.profile.width) + kFloatStorage;
  double worst = 0;
  for (double a = 0; a <= kPi; a += 1.3e-4) worst = std::max(worst, std::abs(t.lookup(a).sum - evaluate(g, a).sum));
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.0);  // the table really interpolates
}

TEST(MappingTable1D, HatLookupWithinKinkBound) {
  MappingFunction g = gaussians(10, 2);
  g.profile.kind = ProfileKind::Hat;
  const int n = 2048;
  const MappingTable1D t(g, n);
  const double h = kPi / (n - 1);
  // At a kink with slope jump 2/w (the peak) linear interpolation errs by at most (2/w) h/4.
  const double bound = h / (2 * g.profile.width) + kFloatStorage;
  for (double a = 0; a <= kPi; a += 1.1e-4) ASSERT_LE(std::abs(t.lookup(a).sum - evaluate(g, a).sum), bound) << a;
}

TEST(MappingTable1D, ColourChannelsMatchDirectEvaluation) {
  MappingFunction g = gaussians(10, 2.5);
  g.colours = {Rgb{1, 0, 0}, Rgb{0, 1, 0}, Rgb{0, 0, 1}};
  const MappingTable1D t(g, recommended_samples(g));
  for (double a = 0; a <= kPi; a += 0.003) {
    const Rgb d = t.lookup(a).rgb - evaluate(g, a).rgb;
    ASSERT_LT(std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)}), 1e-3) << a;
  }
}

TEST(MappingTable2D, LevelZeroRowEqualsG) {
  const MappingFunction g = gaussians(10, 1.5);
  const MappingTable2D t(g, 4096, 8);
  for (int k = 0; k < t.alpha_samples(); ++k) {
    const double a = k * kPi / (t.alpha_samples() - 1);
    ASSERT_NEAR(t.texels()[k].sum, evaluate(g, a).sum, kFloatStorage) << a;
  }
}

TEST(MappingTable2D, IntegerLevelLHasSpacingTwoToTheL) {
  MappingFunction g = gaussians(5, 0.5);
  g.profile.kind = ProfileKind::Hat;
  for (int l = 0; l <= 3; ++l) {
    const double spacing = g.spacing * (1 << l);
    // Maxima (value 1) every 2^l * spacing, nothing half-way between.
    for (int i = 0; i * spacing <= kPi; ++i) {
      EXPECT_NEAR(evaluate_at_level(g, i * spacing, l).sum, 1.0, 1e-12) << l << " " << i;
      if ((i + 0.5) * spacing <= kPi) {
        EXPECT_NEAR(evaluate_at_level(g, (i + 0.5) * spacing, l).sum, 0.0, 1e-12) << l << " " << i;
      }
    }
  }
}

TEST(MappingTable2D, PrototypeWidthGrowsWithLevel) {
  MappingFunction g = gaussians(5, 0.5);
  g.profile.kind = ProfileKind::Hat;
  for (double lambda : {0.0, 0.5, 1.0, 2.3}) {
    const double w = g.profile.width * std::exp2(lambda);
    // Hat of width w: value 1/2 at w/2 from the maximum at 0, whatever the level.
    EXPECT_NEAR(evaluate_at_level(g, 0.5 * w, lambda).sum, 0.5, 1e-12) << lambda;
  }
}

TEST(MappingTable2D, ContinuousInLevelAcrossIntegerLevels) {
  const MappingFunction g = gaussians(10, 1.5);
  for (int l = 1; l < max_level(g); ++l)
    for (double a = 0; a <= kPi; a += 0.002) {
      const double below = evaluate_at_level(g, a, l - 1e-7).sum;
      const double at = evaluate_at_level(g, a, l).sum;
      ASSERT_NEAR(below, at, 1e-5) << "level " << l << " alpha " << a;
    }
}

TEST(MappingTable2D, BilinearLookupMatchesExplicitConstruction) {
  const MappingFunction g = gaussians(10, 1.5);
  const int n = recommended_samples(g);
  const int rows = 16;
  const MappingTable2D t(g, n, rows);
  // Per axis h^2/8 |f''|: in alpha as for the 1D table (width only grows with the level); in
  // lambda the construction's second derivative stays below ~4 (width factor 2^lambda,
  // |d^2 p / d lambda^2| <= (2 ln 2)^2 for a Gaussian, plus the blend), so 4/(8 rows^2).
  const double ha = kPi / (n - 1), hl = 1.0 / rows;
  const double bound = ha * ha / 8 * 2 / (g.profile.width * g.profile.width) + hl * hl / 8 * 4 + kFloatStorage;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> alpha(0, kPi), lambda(0, t.max_lambda());
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const double a = alpha(rng), l = lambda(rng);
    worst = std::max(worst, std::abs(t.lookup(a, l).sum - evaluate_at_level(g, a, l).sum));
  }
  EXPECT_LE(worst, bound);
}

TEST(LevelFromRate, ZeroWhileMaximaAreFarApartThenOneLevelPerHalving) {
  const MappingFunction g = gaussians(10, 1.5);
  const double min_px = 4;
  // Maxima 40 pixels apart: no filtering.
  EXPECT_EQ(level_from_rate(g, g.spacing / 40, min_px), 0.0);
  // Exactly min_px apart: level 0; half that: level 1; a quarter: level 2.
  EXPECT_NEAR(level_from_rate(g, g.spacing / 4, min_px), 0.0, 1e-12);
  EXPECT_NEAR(level_from_rate(g, g.spacing / 2, min_px), 1.0, 1e-12);
  EXPECT_NEAR(level_from_rate(g, g.spacing, min_px), 2.0, 1e-12);
  // Clamped at the coarsest level; no rate, no filtering.
  EXPECT_EQ(level_from_rate(g, 1e6, min_px), max_level(g));
  EXPECT_EQ(level_from_rate(g, 0.0, min_px), 0.0);
  EXPECT_EQ(level_from_rate(g, NAN, min_px), 0.0);
}

TEST(LevelFromRate, JustCloserThanTheMinimumSpacingIsAlreadyFiltered) {
  const MappingFunction g = gaussians(10, 1.5);
  const double min_px = 4;
  // (level 0 is taken without a logarithm where the maxima are far enough apart: the
  // level just past that edge, and every rate, is the formula's own)
  EXPECT_NEAR(level_from_rate(g, 1.01 * g.spacing / min_px, min_px), std::log2(1.01), 1e-12);
  for (double rate = 1e-4; rate < 10; rate *= 1.0137) {
    const double expected = std::clamp(std::log2(rate * min_px / g.spacing), 0.0, double(max_level(g)));
    EXPECT_DOUBLE_EQ(level_from_rate(g, rate, min_px), expected) << rate;
  }
}

}  // namespace
}  // namespace cs::core
