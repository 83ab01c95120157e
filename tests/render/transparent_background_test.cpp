// render_transparent: the coverage and colour it derives from a render over black and one
// over white must composite over any background into what a render over that background
// gives (the claim of its header), and leave the background clear.
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/transparent_background.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::render {
namespace {

TEST(TransparentBackground, CompositedOverAColourItIsTheRenderOverThatColour) {
  const geom::Scene scene = *geom::builtin_scene("sphere");
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.spp = 4;  // edge pixels partly covered: coverage strictly between 0 and 1
  s.camera = scene.camera;
  s.shading = *core::preset("default");
  const auto renderer = make_renderer("cpu");
  const Frame t = render_transparent(*renderer, scene, s, LineStyle{});
  s.background = core::Rgb{0.3, 0.6, 0.9};
  const Frame over = render_with_lines(*renderer, scene, s, LineStyle{});
  ASSERT_EQ(t.alpha.size(), static_cast<std::size_t>(s.width * s.height));
  int clear = 0, covered = 0, partial = 0;
  for (std::size_t i = 0; i < t.alpha.size(); ++i) {
    const float a = t.alpha[i];
    clear += a == 0;
    covered += a == 1;
    partial += a > 0.05f && a < 0.95f;
    for (int c = 0; c < 3; ++c) {
      const double composited = a * t.rgb[3 * i + c] + (1 - a) * s.background[c];
      ASSERT_NEAR(composited, over.rgb[3 * i + c], 1e-5) << "pixel " << i << " channel " << c << " alpha " << a;
    }
  }
  EXPECT_GT(clear, 100);    // the corners
  EXPECT_GT(covered, 300);  // the sphere's middle
  EXPECT_GT(partial, 20);   // its rim
  EXPECT_EQ(t.alpha[0], 0.0f);
  EXPECT_EQ(t.alpha[static_cast<std::size_t>(s.height / 2 * s.width + s.width / 2)], 1.0f);
}

}  // namespace
}  // namespace cs::render
