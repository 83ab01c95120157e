// Spec section 4 on the CPU renderer: filtering removes shimmer where stripes crowd and
// leaves alone what needs no filtering. render_gltest runs the same checks on GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/reference_model.h"
#include "support/shimmer.h"

namespace cs::render {
namespace {

TEST(Antialiasing, RemovesShimmerAndSparesCloseViews) { test::check_antialiasing(*make_renderer("cpu")); }

TEST(Antialiasing, FilteredAovsHoldTheFilteredValues) {
  // With --aa on, each pixel's s_c is g_c at the level its own rate of alpha asks for:
  // lambda = clamp(log2(|grad alpha| min_spacing_px / spacing), 0, coarsest), the gradient
  // from alpha's differences to the other pixels of its 2x2 quad (quads counted from the
  // bottom-left, as GL counts). All of it is computed here from the alpha AOV.
  auto cpu = make_renderer("cpu");
  RenderSettings s = test::distant_heightfield();
  s.aovs = {Aov::SC, Aov::Alpha, Aov::Mask};
  s.aa = true;
  ASSERT_TRUE(s.shading.cycle.arccos);  // alpha is then g_c's argument
  const Frame on = cpu->render(*geom::builtin_scene("heightfield"), s);
  const core::MappingFunction& g = s.shading.cycle.g;
  const int coarsest = std::max(0, static_cast<int>(std::ceil(std::log2(M_PI / g.spacing))));
  int checked = 0, filtered = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int px = x ^ 1, py = s.height - 1 - ((s.height - 1 - y) ^ 1);
      if (px >= s.width || py < 0 || py >= s.height) continue;
      if (on.aov(x, y, 2) != 1 || on.aov(px, y, 2) != 1 || on.aov(x, py, 2) != 1) continue;
      const double a = on.aov(x, y, 1), dx = on.aov(px, y, 1) - a, dy = on.aov(x, py, 1) - a;
      const double rate = std::sqrt(dx * dx + dy * dy);
      const double lambda = rate > 0 ? std::clamp(std::log2(rate * s.aa_min_spacing_px / g.spacing), 0.0,
                                                  static_cast<double>(coarsest))
                                     : 0.0;
      // alpha is stored in float (6e-8 relative, ~1e-7 rad): the rate is off by ~2e-7 rad,
      // lambda by 3e-7 / rate; at the rates that filter (a level above 0 needs 4e-3 rad a
      // pixel here) that is 1e-4 of a level, which moves s_c by under 1e-3.
      EXPECT_NEAR(on.aov(x, y, 0), test::ref_filtered_mapping(g, a, lambda), 1e-3) << x << "," << y << " level " << lambda;
      ++checked;
      filtered += lambda > 1;
      if (::testing::Test::HasFailure()) return;
    }
  EXPECT_GT(checked, s.width * s.height / 5);  // the distant heightfield: 22% of the image (4231 pixels)
  EXPECT_GT(filtered, checked / 4) << "the view must ask for filtering";
}

}  // namespace
}  // namespace cs::render
