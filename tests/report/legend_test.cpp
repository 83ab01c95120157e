// The legends of a picture (legend.h): a scene's coloured field lines get the colour bar of
// their map over the key's range, its edges the key of the classes present, stacked below
// a map's legend; a legend asked for in vain is named.
#include <cs/core/colour_map.h>
#include <cs/report/legend.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "report/test_image.h"

namespace cs::report {
namespace {

using test::Image;

// The rows (top, bottom) where pixels of colour `c` (within `tol`) appear; (-1, -1) if none.
std::pair<int, int> rows_of(const Image& image, const core::Rgb& c, double tol = 1e-6, int* count = nullptr) {
  int top = -1, bottom = -1, n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (glm::distance(image.at(x, y), c) < tol) {
        if (top < 0) top = y;
        bottom = y, ++n;
      }
  if (count) *count = n;
  return {top, bottom};
}

geom::Scene coloured_scene() {
  geom::Scene s;
  s.curve_key = geom::Scene::CurveColourKey{"speed", "|v|, the field's units", "viridis", 3, 25};
  s.line_key = {{"G0 crease", {0.9, 0.1, 0.1}}, {"G1 tangent", {1.0, 0.85, 0.0}}};
  return s;
}

TEST(Legends, FieldLinesGetTheirMapsBarAndEdgesTheirClassesKey) {
  const geom::Scene scene = coloured_scene();
  const std::vector<Legend> legends = scene_legends(scene, core::AnalysisParams{}, std::nullopt);
  ASSERT_EQ(legends.size(), 2u);
  const auto* bar = std::get_if<ColourBar>(&legends[0]);
  ASSERT_NE(bar, nullptr);
  EXPECT_EQ(bar->title, "speed");
  EXPECT_EQ(bar->lo, 3);
  EXPECT_EQ(bar->hi, 25);
  const auto viridis = core::ColourMap::named("viridis");
  // The bar's colours are the lines' colours: the map over the key's range.
  EXPECT_EQ(bar->colour(3), viridis->at(0));
  EXPECT_EQ(bar->colour(25), viridis->at(1));
  EXPECT_EQ(bar->colour(14), viridis->at(0.5));
  EXPECT_FALSE(bar->note.empty()) << "says how to read shaded lines";
  const auto* key = std::get_if<Key>(&legends[1]);
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->rows, scene.line_key);

  // Drawn: the bar's ends at the top right, the key's swatches (14 x 13 each) below the bar.
  Image image(640, 480);
  ASSERT_TRUE(draw_legends(image.width, image.height, image.rgb, legends));
  const auto [lo_top, lo_bottom] = rows_of(image, viridis->at(0.0), 0.02);  // the bar's bottom rows
  int red = 0, yellow = 0;
  const auto [red_top, red_bottom] = rows_of(image, {0.9, 0.1, 0.1}, 1e-6, &red);
  const auto [yellow_top, yellow_bottom] = rows_of(image, {1.0, 0.85, 0.0}, 1e-6, &yellow);
  EXPECT_EQ(red, 14 * 13);
  EXPECT_EQ(yellow, 14 * 13);
  ASSERT_GE(lo_top, 0);
  EXPECT_GT(red_top, lo_bottom) << "the key lies below the bar";
  EXPECT_GT(yellow_top, red_bottom) << "rows in order";
  // Nothing drawn outside the right half (the legends' column).
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width / 2; ++x) ASSERT_EQ(image.at(x, y), core::Rgb(0.5)) << x << "," << y;
}

TEST(Legends, TheMapsLegendComesFirstAndOnlyWhatFitsIsDrawn) {
  core::AnalysisParams draft;
  draft.kind = core::AnalysisKind::Draft;
  const std::vector<Legend> legends = scene_legends(coloured_scene(), draft, std::nullopt);
  ASSERT_EQ(legends.size(), 3u);
  EXPECT_EQ(std::get<Key>(legends[0]).heading, "draft against the pull");
  // 200 x 150: the draft key fits, the bar below it does not: false, the first drawn.
  Image small(200, 150);
  EXPECT_FALSE(draw_legends(small.width, small.height, small.rgb, legends));
  int positive = 0;
  (void)rows_of(small, core::draft_colour(core::DraftClass::Positive), 1e-6, &positive);
  EXPECT_EQ(positive, 14 * 13);
  // A key too tall for the image is left out; a smaller one after it is still drawn.
  Key tall{"tall", {}};
  for (int i = 0; i < 7; ++i) tall.rows.push_back({"row", {0.2, 0.3, 0.9}});
  const Key small_key{"small", {{"one", {0.9, 0.2, 0.6}}}};
  Image both(200, 150);
  EXPECT_FALSE(draw_legends(both.width, both.height, both.rgb, {tall, small_key}));
  int tall_rows = 0, small_rows = 0;
  (void)rows_of(both, {0.2, 0.3, 0.9}, 1e-6, &tall_rows);
  (void)rows_of(both, {0.9, 0.2, 0.6}, 1e-6, &small_rows);
  EXPECT_EQ(tall_rows, 0);
  EXPECT_EQ(small_rows, 14 * 13);
  Image tiny(199, 150);  // under the minimum: nothing
  EXPECT_FALSE(draw_legends(tiny.width, tiny.height, tiny.rgb, legends));
  EXPECT_EQ(tiny.rgb, std::vector<float>(tiny.rgb.size(), 0.5f));
}

TEST(Legends, ALegendAskedForInVainIsNamed) {
  EXPECT_NE(legend_problem(geom::Scene{}, core::AnalysisParams{}).find("--legend: there is nothing to explain"),
            std::string::npos);
  EXPECT_EQ(legend_problem(coloured_scene(), core::AnalysisParams{}), "");
  core::AnalysisParams curvature;
  curvature.kind = core::AnalysisKind::Curvature;
  EXPECT_EQ(legend_problem(geom::Scene{}, curvature), "");
}

}  // namespace
}  // namespace cs::report
