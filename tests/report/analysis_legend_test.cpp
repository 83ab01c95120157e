// The analysis maps' legends: the bar shows the map's own colours from the range's top to
// its bottom, the draft key the four class colours, labels are drawn, and nothing is drawn
// into an image too small for them.
#include <cs/core/analysis.h>
#include <cs/report/analysis_legend.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "report/test_image.h"

namespace cs::report {
namespace {

using test::Image;

// The pixels (x, y) of `image` whose colour is `c` (within 1e-6).
int count(const Image& image, const core::Rgb& c) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += glm::distance(image.at(x, y), c) < 1e-6;
  return n;
}

// The map's legend alone, drawn as render --legend draws it (false: none, or it did not fit).
bool draw_map_legend(int width, int height, std::vector<float>& rgb, const core::AnalysisParams& p,
                     const std::optional<std::pair<double, double>>& range) {
  const std::optional<Legend> legend = analysis_legend(p, range);
  return legend && draw_legends(width, height, rgb, {*legend});
}

TEST(AnalysisLegend, BarRunsThroughTheMapsColoursFromHiToLo) {
  core::AnalysisParams p;
  p.kind = core::AnalysisKind::Curvature;
  p.quantity = core::CurvatureQuantity::Mean;
  const std::pair range{-2.0, 3.0};
  Image image(400, 300);
  ASSERT_TRUE(draw_map_legend(image.width, image.height, image.rgb, p, range));
  // The bar's column: the one whose top pixel is the map's colour at hi (to rounding).
  int bar_x = -1, bar_top = -1;
  for (int y = 0; y < 100 && bar_x < 0; ++y)
    for (int x = image.width / 2; x < image.width; ++x)
      if (glm::distance(image.at(x, y), core::analysis_colour(3.0, range, p)) < 0.02) {
        bar_x = x, bar_top = y;
        break;
      }
  ASSERT_GE(bar_x, 0) << "no pixel of the top colour";
  // Down the bar, values fall from hi to lo: each row's colour is the map's at its value.
  int bar_bottom = bar_top;
  while (bar_bottom + 1 < image.height && glm::distance(image.at(bar_x, bar_bottom + 1), image.at(bar_x, bar_bottom)) < 0.05)
    ++bar_bottom;
  const int rows = bar_bottom - bar_top + 1;
  EXPECT_EQ(rows, 100);  // a third of the height
  for (int j = 0; j < rows; ++j) {
    const double value = 3.0 - 5.0 * (j + 0.5) / rows;
    EXPECT_LT(glm::distance(image.at(bar_x, bar_top + j), core::analysis_colour(value, range, p)), 1e-5) << j;
  }
  // Labels: light text on the panel beside the bar.
  int text = 0;
  for (int y = bar_top; y <= bar_bottom; ++y)
    for (int x = bar_x + 16; x < image.width; ++x) text += image.at(x, y).r > 0.8;
  EXPECT_GT(text, 30);
  // The rest of the image is untouched.
  EXPECT_EQ(glm::distance(image.at(5, image.height - 5), core::Rgb{0.5}), 0.0);
}

TEST(AnalysisLegend, DraftKeyShowsTheFourClasses) {
  core::AnalysisParams p;
  p.kind = core::AnalysisKind::Draft;
  Image image(400, 300);
  ASSERT_TRUE(draw_map_legend(image.width, image.height, image.rgb, p, std::nullopt));
  for (auto c : {core::DraftClass::Positive, core::DraftClass::Negative, core::DraftClass::InBetween,
                 core::DraftClass::Vertical})
    EXPECT_GT(count(image, core::draft_colour(c)), 100) << core::to_string(c);
}

TEST(AnalysisLegend, NothingIsDrawnWhereItDoesNotFitOrHasNoRange) {
  core::AnalysisParams p;
  p.kind = core::AnalysisKind::Curvature;
  Image small(kLegendMinWidth - 1, 300);
  const std::vector<float> before = small.rgb;
  EXPECT_FALSE(draw_map_legend(small.width, small.height, small.rgb, p, std::pair{0.0, 1.0}));
  EXPECT_EQ(small.rgb, before);
  Image big(400, 300);
  EXPECT_FALSE(draw_map_legend(big.width, big.height, big.rgb, p, std::nullopt));
  p.kind = core::AnalysisKind::None;
  EXPECT_FALSE(draw_map_legend(big.width, big.height, big.rgb, p, std::pair{0.0, 1.0}));
}

}  // namespace
}  // namespace cs::report
