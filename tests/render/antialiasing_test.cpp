// Spec section 4 on the CPU renderer: filtering removes shimmer where stripes crowd and
// leaves alone what needs no filtering. render_gltest runs the same checks on GL.
#include <gtest/gtest.h>

#include "support/shimmer.h"

namespace cs::render {
namespace {

TEST(Antialiasing, RemovesShimmerAndSparesCloseViews) { test::check_antialiasing(*make_renderer("cpu")); }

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
