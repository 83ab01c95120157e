// GlRenderer::render_to_texture (the viewer's frame, kept on the GPU) against render(): the
// same colour, the samples averaged, and what it cannot draw alone refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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


// A new look whose programs are still compiling (held back here: llvmpipe compiles before
// returning) draws the last look in the new view until they are ready, where the caller
// lets it (the viewer); else, and where there is no last look, it waits.
TEST(RenderToTexture, ANewLookStillCompilingDrawsTheLastLookUntilReady) {
  GlRenderer gl;
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.meshes.push_back(geom::tessellate_sphere({0.6, 0.3, 0.5}, 0.4, 12, 24));  // both kinds of program
  RenderSettings phong;
  phong.width = 80, phong.height = 60;
  phong.camera = scene.camera;
  phong.shading = *core::preset("phong");
  FrameTexture shown;
  ASSERT_TRUE(gl.render_to_texture(scene, phong, shown, false));

  RenderSettings cycle = phong;
  cycle.shading = *core::preset("default");
  cycle.camera.eye += glm::dvec3(0.4, 0.3, 0.0);  // and a new view
  gl.delay_programs_for_testing(2);
  std::vector<std::vector<float>> drawn;
  std::vector<bool> own;
  for (int call = 0; call < 3; ++call) {
    own.push_back(gl.render_to_texture(scene, cycle, shown, false));
    drawn.push_back(shown.read_rgb());
  }
  EXPECT_EQ(own, (std::vector<bool>{false, false, true}));

  RenderSettings phong_in_the_new_view = phong;
  phong_in_the_new_view.camera = cycle.camera;
  const Frame old_look = gl.render(scene, phong_in_the_new_view), new_look = gl.render(scene, cycle);
  ASSERT_GT(max_difference(old_look.rgb, new_look.rgb), 0.2);  // the two looks tell apart
  const double bound = 1.96e-3 + 2.5e-4 * 2;  // as ShowsWhatRenderReadsBack's, one sample
  EXPECT_LT(max_difference(drawn[0], old_look.rgb), bound);
  EXPECT_LT(max_difference(drawn[1], old_look.rgb), bound);
  EXPECT_LT(max_difference(drawn[2], new_look.rgb), bound);

  // Waiting (the default), a new look is drawn at once in its own programs.
  gl.delay_programs_for_testing(5);
  RenderSettings hatched = cycle;
  hatched.shading = *core::preset("hatched");
  EXPECT_TRUE(gl.render_to_texture(scene, hatched, shown));
  EXPECT_LT(max_difference(shown.read_rgb(), gl.render(scene, hatched).rgb), bound);
}

// No look drawn before: nothing to show meanwhile, so it waits for its own programs.
TEST(RenderToTexture, TheFirstFrameWaitsForItsPrograms) {
  GlRenderer gl;
  const geom::Scene scene = *geom::builtin_scene("torus");
  RenderSettings s;
  s.width = 80, s.height = 60;
  s.camera = scene.camera;
  gl.delay_programs_for_testing(5);
  FrameTexture shown;
  EXPECT_TRUE(gl.render_to_texture(scene, s, shown, false));
  EXPECT_LT(max_difference(shown.read_rgb(), gl.render(scene, s).rgb), 1.96e-3 + 2.5e-4 * 2);
}

}  // namespace
}  // namespace cs::render::gl
