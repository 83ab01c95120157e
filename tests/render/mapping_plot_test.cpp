#include <cs/core/presets.h>
#include <cs/render/mapping_plot.h>
#include <gtest/gtest.h>

namespace cs::render {
namespace {

TEST(MappingPlot, DrawsCurvesWhereTheFunctionPeaks) {
  core::ShadingParams p = *core::preset("default");
  p.cycle.g.profile = {core::ProfileKind::Box, core::radians(1)};
  p.cycle.g.spacing = core::radians(30);  // maxima at 0, 30, ..., 180 degrees
  const PlotImage img = plot_mapping_functions(p, 361, 300);
  ASSERT_EQ(img.width, 361);
  const auto black = [&](int x, int y) {
    const float* c = &img.rgb[3 * (static_cast<std::size_t>(y) * img.width + x)];
    return c[0] < 0.1f && c[1] < 0.1f && c[2] < 0.1f;
  };
  // Top panel (rows 0..~95): the curve reaches the top row only near the maxima.
  int top_row_hits = 0, near_peaks = 0;
  for (int x = 0; x < img.width; ++x)
    for (int y = 0; y < 5; ++y)
      if (black(x, y)) {
        ++top_row_hits;
        const int deg = static_cast<int>(x / 2.0 + 0.5);
        near_peaks += (deg % 30 <= 1 || deg % 30 >= 29);
      }
  EXPECT_GT(top_row_hits, 0);
  EXPECT_EQ(near_peaks, top_row_hits);
}

}  // namespace
}  // namespace cs::render
