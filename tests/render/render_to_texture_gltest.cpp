// GlRenderer::render_to_texture (the viewer's frame, kept on the GPU) against render(): the
// same colour, the samples averaged, and what it cannot draw alone refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/triangle_mesh.h>

#include "gl/frame_texture.h"
#include "gl/gl_renderer.h"

namespace cs::render::gl {
namespace {

double max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, static_cast<double>(std::abs(a[i] - b[i])));
  return d;
}

TEST(RenderToTexture, ShowsWhatRenderReadsBack) {
  GlRenderer gl;
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.meshes.push_back(geom::tessellate_sphere({0.6, 0.3, 0.5}, 0.4, 12, 24));  // a mesh in front of the analytic one
  RenderSettings s;
  s.width = 96, s.height = 64;
  s.camera = scene.camera;
  for (const char* preset : {"default", "hatched"})
    for (const int spp : {1, 4}) {
      s.shading = *core::preset(preset);
      s.spp = spp;
      ASSERT_TRUE(GlRenderer::renders_to_texture(s));
      const Frame read_back = gl.render(scene, s);
      FrameTexture shown;
      gl.render_to_texture(scene, s, shown);
      ASSERT_EQ(shown.width(), s.width);
      ASSERT_EQ(shown.height(), s.height);
      EXPECT_TRUE(shown.bottom_up());
      const std::vector<float> rgb = shown.read_rgb();
      ASSERT_EQ(rgb.size(), read_back.rgb.size());
      // Each sample is drawn with the window's 8 bits (rounded by up to 0.5/255 = 1.96e-3) and
      // blended into half floats (11 significant bits: a value up to 1 rounds by up to 2.4e-4
      // a blend, and once more as stored): 1.96e-3 + 2.5e-4 (spp + 1) bounds it.
      EXPECT_LT(max_difference(rgb, read_back.rgb), 1.96e-3 + 2.5e-4 * (spp + 1)) << preset << " spp " << spp;
      // Something was drawn: the objects differ from the background.
      int lit = 0;
      for (std::size_t p = 0; p < rgb.size() / 3; ++p) lit += std::abs(rgb[3 * p + 1] - read_back.rgb[1]) > 0.05f;
      EXPECT_GT(lit, s.width * s.height / 10) << preset;
    }
}

TEST(RenderToTexture, KeepsItsTextureAndRefusesWhatIsReadBack) {
  GlRenderer gl;
  const geom::Scene scene = *geom::builtin_scene("torus");
  RenderSettings s;
  s.width = 40, s.height = 30;
  s.camera = scene.camera;
  FrameTexture shown;
  gl.render_to_texture(scene, s, shown);
  const unsigned first = shown.id();
  gl.render_to_texture(scene, s, shown);
  EXPECT_EQ(shown.id(), first);  // the same size: the same texture, drawn again
  s.aovs = {Aov::SC};
  EXPECT_FALSE(GlRenderer::renders_to_texture(s));
  EXPECT_THROW(gl.render_to_texture(scene, s, shown), std::invalid_argument);
  s.aovs.clear();
  s.analysis.kind = core::AnalysisKind::Curvature;
  EXPECT_FALSE(GlRenderer::renders_to_texture(s));
}

}  // namespace
}  // namespace cs::render::gl
