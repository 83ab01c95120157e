// Edge labels over an image: each label is drawn around where the camera projects its point,
// in its colour on a dark box, and nowhere else; labels outside the image or behind a
// nearer surface are left out; a transparent image becomes opaque under the boxes.
#include <cs/report/edge_labels.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::report {
namespace {

constexpr float kGrey = 0.5f;

struct Image {
  int width, height;
  std::vector<float> rgb;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, kGrey) {}
  [[nodiscard]] bool changed(int x, int y) const {
    const float* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return p[0] != kGrey || p[1] != kGrey || p[2] != kGrey;
  }
  [[nodiscard]] bool red(int x, int y) const {  // the label's text: red over the dark box
    const float* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return p[0] > 0.5f && p[1] < 0.2f && p[2] < 0.2f;
  }
};

// An orthographic camera looking down -z at a 4 x 3 view of world units: world (x, y) is
// pixel (100 + 50 x, 75 - 50 y) in a 200 x 150 image.
geom::Camera camera() {
  geom::Camera c;
  c.projection = geom::Projection::Orthographic;
  c.eye = {0, 0, 10};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.view_height = 3;
  return c;
}

// A label's box is the text's width and 13 px, with 2 px around: within this of its point.
constexpr int kHalfWidth = 12, kHalfHeight = 9;

TEST(EdgeLabels, EachLabelIsDrawnAtItsProjectedPointAndNowhereElse) {
  Image image(200, 150);
  const std::vector<geom::Label> labels{{{0, 0, 0}, "55", {1, 0, 0}}, {{1, 1, 0}, "7", {1, 0, 0}}};
  ASSERT_EQ(draw_edge_labels(image.width, image.height, image.rgb, camera(), labels), 2);
  const int centres[2][2] = {{100, 75}, {150, 25}};
  int red_near[2] = {0, 0};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      bool near = false;
      for (int k = 0; k < 2; ++k)
        if (std::abs(x - centres[k][0]) <= kHalfWidth && std::abs(y - centres[k][1]) <= kHalfHeight) {
          near = true;
          red_near[k] += image.red(x, y);
        }
      if (!near) {
        EXPECT_FALSE(image.changed(x, y)) << x << ", " << y;
      }
    }
  // The digits' strokes: a few dozen pixels each in the label's colour.
  EXPECT_GT(red_near[0], 15);
  EXPECT_GT(red_near[1], 8);
  // The box behind the text is dark, so the colour reads on any surface.
  EXPECT_LT(image.rgb[3 * (75 * 200 + 100 - 8)], 0.2f);
}

TEST(EdgeLabels, LabelsOutsideTheImageOrHiddenAreLeftOut) {
  Image image(200, 150);
  // Outside the view (x = 2.5 is pixel 225), behind the eye, and behind a surface at depth 9.
  const std::vector<geom::Label> labels{{{2.5, 0, 0}, "1", {1, 0, 0}}, {{0, 0, 20}, "2", {1, 0, 0}},
                                        {{-1, 0, 0}, "3", {1, 0, 0}}};
  const SurfaceDepth wall = [](int, int) { return 9.0; };  // the labels lie at depth 10
  EXPECT_EQ(draw_edge_labels(image.width, image.height, image.rgb, camera(), labels, nullptr, wall, 0.5), 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ASSERT_FALSE(image.changed(x, y)) << x << ", " << y;
  // Within the tolerance of the surface, or where no surface is (depth 0), it shows.
  EXPECT_EQ(draw_edge_labels(image.width, image.height, image.rgb, camera(), {labels[2]}, nullptr, wall, 1.5), 1);
  const SurfaceDepth none = [](int, int) { return 0.0; };
  EXPECT_EQ(draw_edge_labels(image.width, image.height, image.rgb, camera(), {labels[2]}, nullptr, none, 0), 1);
}

TEST(EdgeLabels, ABoxAtTheBorderIsMovedInsideAndMadeOpaque) {
  Image image(200, 150);
  std::vector<float> alpha(200 * 150, 0.0f);
  // At the top-left corner pixel: the box would reach outside; it starts at (0, 0) instead.
  const std::vector<geom::Label> labels{{{-1.99, 1.49, 0}, "123", {1, 0, 0}}};
  ASSERT_EQ(draw_edge_labels(image.width, image.height, image.rgb, camera(), labels, &alpha), 1);
  EXPECT_TRUE(image.changed(0, 0));
  EXPECT_EQ(alpha[0], 1.0f);
  int opaque = 0, red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      opaque += alpha[static_cast<std::size_t>(y) * 200 + x] == 1.0f;
      red += image.red(x, y);
      if (x > 40 || y > 20) {
        EXPECT_FALSE(image.changed(x, y)) << x << ", " << y;
      }
    }
  EXPECT_GT(red, 20);
  EXPECT_EQ(opaque, (3 * 7 + 4) * 17);  // three 7 px glyphs and the padding, by 13 + 4 rows
}

}  // namespace
}  // namespace cs::report
