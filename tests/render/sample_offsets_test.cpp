// The supersampling pattern both backends share (render::sample_offset).
#include <cs/render/sample_offsets.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cs::render {
namespace {

TEST(SampleOffsets, TheFirstSampleIsThePixelsCentreAndTheRestFollowR2) {
  EXPECT_EQ(sample_offset(0), std::make_pair(0.5, 0.5));
  // R2 (Roberts 2018): alpha = (1/g, 1/g^2), g the real root of x^3 = x + 1 (found here by
  // Newton's method, not taken from the code).
  double g = 1.5;
  for (int i = 0; i < 50; ++i) g -= (g * g * g - g - 1) / (3 * g * g - 1);
  for (int s = 1; s < 200; ++s) {
    const auto [x, y] = sample_offset(s);
    const double ex = std::fmod(0.5 + s / g, 1.0), ey = std::fmod(0.5 + s / (g * g), 1.0);
    EXPECT_NEAR(x, ex, 1e-9) << s;
    EXPECT_NEAR(y, ey, 1e-9) << s;
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    EXPECT_GE(y, 0.0);
    EXPECT_LT(y, 1.0);
  }
}

TEST(SampleOffsets, AnyCountCoversThePixelEvenly) {
  // For 4, 16 and 64 samples each quarter of the pixel holds a quarter of them, within a
  // few: a low-discrepancy sequence, not clusters.
  for (const int n : {4, 16, 64}) {
    std::vector<int> quarter(4, 0);
    for (int s = 0; s < n; ++s) {
      const auto [x, y] = sample_offset(s);
      ++quarter[(x < 0.5 ? 0 : 1) + (y < 0.5 ? 0 : 2)];
    }
    for (int q : quarter) EXPECT_NEAR(q, n / 4, std::max(1, n / 16)) << n << " samples";
  }
}

}  // namespace
}  // namespace cs::render
