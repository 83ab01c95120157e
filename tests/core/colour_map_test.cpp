// The colour maps against their published end and middle colours, and viridis' defining
// property: its lightness rises monotonically.
#include <cs/core/colour_map.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::core {
namespace {

void expect_rgb(const Rgb& a, const Rgb& b, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-3) << what;
}

TEST(ColourMap, EndsAndMiddlesAreThePublishedColours) {
  const ColourMap v = *ColourMap::named("viridis");
  expect_rgb(v.at(0), {0.267004, 0.004874, 0.329415}, "viridis 0");
  expect_rgb(v.at(0.5), {0.127568, 0.566949, 0.550556}, "viridis 0.5");
  expect_rgb(v.at(1), {0.993248, 0.906157, 0.143936}, "viridis 1");
  const ColourMap cw = *ColourMap::named("cool-warm");
  expect_rgb(cw.at(0), {0.230, 0.299, 0.754}, "cool-warm 0");
  expect_rgb(cw.at(0.5), {0.865, 0.865, 0.865}, "cool-warm 0.5");
  expect_rgb(cw.at(1), {0.706, 0.016, 0.150}, "cool-warm 1");
  expect_rgb(ColourMap::named("grey")->at(0.25), {0.25, 0.25, 0.25}, "grey");
  expect_rgb(v.at(-3), v.at(0), "clamped below");
  expect_rgb(v.at(7), v.at(1), "clamped above");
  expect_rgb(v.at(NAN), v.at(0), "NaN");
  EXPECT_FALSE(ColourMap::named("jet"));
  for (const auto& n : ColourMap::names()) EXPECT_TRUE(ColourMap::named(n)) << n;
}

TEST(ColourMap, ViridisLightnessRises) {
  const ColourMap v = *ColourMap::named("viridis");
  const auto luma = [](const Rgb& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  for (int i = 1; i <= 100; ++i) EXPECT_GT(luma(v.at(i / 100.0)), luma(v.at((i - 1) / 100.0))) << i;
}

}  // namespace
}  // namespace cs::core
