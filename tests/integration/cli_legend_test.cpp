// `render --legend` beside field lines coloured by speed: the image gains the colour bar at
// its top right (the map's end colours there) and is unchanged elsewhere; a legend with
// nothing to explain is refused with one line, nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <cs/core/colour_map.h>
#include <cs/io/image_writers.h>

#include "integration/cli_run.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

// Whether a pixel of `image` in columns [x0, width) has colour `c` within one 8-bit step.
bool has_colour(const io::RgbImage& image, int x0, const core::Rgb& c) {
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < image.width; ++x) {
      const float* p = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)];
      if (std::abs(p[0] - c.r) <= 1.0 / 255 && std::abs(p[1] - c.g) <= 1.0 / 255 && std::abs(p[2] - c.b) <= 1.0 / 255)
        return true;
    }
  return false;
}

TEST(CliLegend, FieldLinesColouredBySpeedGetTheirColourBar) {
  const fs::path dir = temp_dir();
  const std::vector<std::string> args{"render", "--field", "abc", "--random", "30", "--colour-by", "speed",
                                      "--size", "480x240", "--backend", "cpu"};
  std::vector<std::string> plain = args, with = args;
  plain.insert(plain.end(), {"-o", (dir / "plain.png").string()});
  with.insert(with.end(), {"--legend", "-o", (dir / "legend.png").string()});
  const CliResult a = run_cycleshade(plain), b = run_cycleshade(with);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const io::RgbImage without = io::read_png(dir / "plain.png"), legend = io::read_png(dir / "legend.png");
  ASSERT_EQ(without.rgb.size(), legend.rgb.size());
  // The left half is the same picture; the right half has the bar with viridis' two ends.
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 240; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * 480 + x) + c;
        ASSERT_EQ(without.rgb[i], legend.rgb[i]) << x << "," << y;
      }
  EXPECT_NE(without.rgb, legend.rgb);
  const auto viridis = core::ColourMap::named("viridis");
  EXPECT_TRUE(has_colour(legend, 240, viridis->at(1.0 / 160)));  // the bar's bottom row (80 rows: half a row in)
  EXPECT_TRUE(has_colour(legend, 240, viridis->at(1 - 1.0 / 160)));
  EXPECT_FALSE(has_colour(without, 240, viridis->at(1.0 / 160)));  // the shaded lines alone have neither
  EXPECT_FALSE(has_colour(without, 240, viridis->at(1 - 1.0 / 160)));

  expect_one_line_error({"render", "--scene", "torus", "--size", "40x30"}, {"--legend"},
                        {"-o", (dir / "bad.png").string()}, "--legend: there is nothing to explain",
                        (dir / "bad.png").string());
}

}  // namespace
}  // namespace cs::test
