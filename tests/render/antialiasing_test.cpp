// Spec section 4 on the CPU renderer: filtering removes shimmer where stripes crowd and
// leaves alone what needs no filtering. render_gltest runs the same checks on GL.
#include <gtest/gtest.h>

#include "support/shimmer.h"

namespace cs::render {
namespace {

TEST(Antialiasing, ShimmerDropsAtLeastThreefoldOnADistantHeightfield) {
  auto cpu = make_renderer("cpu");
  RenderSettings s = test::distant_heightfield();
  s.aa = false;
  const double off = test::shimmer(*cpu, s);
  s.aa = true;
  const double on = test::shimmer(*cpu, s);
  std::printf("shimmer: aa off %.4f, aa on %.4f, ratio %.2f\n", off, on, off / on);
  EXPECT_GE(off / on, 3.0);
}

TEST(Antialiasing, CloseViewIsLeftUnfiltered) {
  auto cpu = make_renderer("cpu");
  RenderSettings s = test::close_heightfield();
  ASSERT_GE(test::closest_maxima_px(*cpu, s), 8.0) << "the close view must keep maxima 8 pixels apart";
  s.aa = false;
  const Frame off = cpu->render(*geom::builtin_scene("heightfield"), s);
  s.aa = true;
  const Frame on = cpu->render(*geom::builtin_scene("heightfield"), s);
  EXPECT_LE(test::mean_abs_difference(off, on), 1.0 / 255);
}

TEST(Antialiasing, FilteredAovsHoldTheFilteredValues) {
  auto cpu = make_renderer("cpu");
  RenderSettings s = test::distant_heightfield();
  s.aovs = {Aov::SC, Aov::Mask};
  s.aa = false;
  const Frame off = cpu->render(*geom::builtin_scene("heightfield"), s);
  s.aa = true;
  const Frame on = cpu->render(*geom::builtin_scene("heightfield"), s);
  double diff = 0;
  for (std::size_t i = 0; i < on.aov_data.size(); i += 2) diff += std::abs(on.aov_data[i] - off.aov_data[i]);
  EXPECT_GT(diff, 10.0);  // s_c changed where the levels rose
}

}  // namespace
}  // namespace cs::render
