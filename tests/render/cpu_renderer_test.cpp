#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include <glm/geometric.hpp>

#include "support/reference_model.h"

namespace cs::render {
namespace {

using core::Vec3;

// The unit sphere seen orthographically down -z with a headlight, with every AOV.
RenderSettings ortho_sphere_settings(int size) {
  RenderSettings s;
  s.width = s.height = size;
  s.camera.projection = geom::Projection::Orthographic;
  s.camera.eye = {0, 0, 5};
  s.camera.view_height = 2.5;
  s.light.direction = {0, 0, 1};
  s.shading = *core::preset("fig8c");
  s.aovs = {Aov::SC, Aov::Alpha, Aov::NX, Aov::NY, Aov::NZ, Aov::Mask, Aov::Depth, Aov::NdotL};
  s.aa = false;  // compared with the unfiltered closed form
  return s;
}

TEST(CpuRenderer, OrthographicSphereAovsMatchTheClosedForm) {
  const RenderSettings s = ortho_sphere_settings(96);
  const Frame f = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  int inside = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      // Pixel centre on the image plane; the sphere's normal there is (u, v, sqrt(1-u^2-v^2)).
      const double u = ((x + 0.5) / f.width - 0.5) * 2.5, v = (0.5 - (y + 0.5) / f.height) * 2.5;
      const double r2 = u * u + v * v;
      if (std::abs(r2 - 1.0) < 0.02) continue;  // too close to the rim to call
      ASSERT_EQ(f.aov(x, y, 5), r2 < 1 ? 1.0f : 0.0f) << x << "," << y;
      if (r2 >= 1) continue;
      ++inside;
      const double nz = std::sqrt(1 - r2);
      EXPECT_NEAR(f.aov(x, y, 2), u, 1e-6);
      EXPECT_NEAR(f.aov(x, y, 3), v, 1e-6);
      EXPECT_NEAR(f.aov(x, y, 4), nz, 1e-6);
      EXPECT_NEAR(f.aov(x, y, 6), 5 - nz, 1e-5);
      EXPECT_NEAR(f.aov(x, y, 7), nz, 1e-6);
      // Headlight: R.V = 2 (N.V)^2 - 1, so alpha = 2 arccos(N.V).
      const double alpha = 2 * std::acos(nz);
      EXPECT_NEAR(f.aov(x, y, 1), alpha, 2e-6);
      EXPECT_NEAR(f.aov(x, y, 0), test::ref_mapping(s.shading.cycle.g, alpha), 1e-4);
    }
  EXPECT_GT(inside, 4000);  // the disc covers pi/4 (1/1.25)^2 = 50% of the pixels
}

TEST(CpuRenderer, IsophotesAreEquidistantInTheAngleOfNdotL) {
  // The sphere lit from the side: the isophotes' maxima lie where arccos(N.L) is a multiple
  // of the spacing, whatever the view. Each peak pixel (s_c a local maximum along its row
  // and column) is checked against its own pixel's step in that angle.
  RenderSettings s = ortho_sphere_settings(160);
  s.light.direction = {1, 0.5, 0.6};
  core::apply_mode(s.shading, core::Mode::Isophotes);
  const double spacing = s.shading.cycle.g.spacing;
  const Frame f = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  const auto angle = [&](int x, int y) { return std::acos(std::clamp(static_cast<double>(f.aov(x, y, 7)), -1.0, 1.0)); };
  int peaks = 0;
  for (int y = 2; y + 2 < f.height; ++y)
    for (int x = 2; x + 2 < f.width; ++x) {
      bool inside = true;
      for (int d = -2; d <= 2; ++d) inside = inside && f.aov(x + d, y, 5) > 0 && f.aov(x, y + d, 5) > 0;
      const float c = f.aov(x, y, 0);
      if (!inside || c < 0.9f) continue;
      // A maximum across the stripe: of the neighbours along the angle's gradient.
      const double gx = angle(x + 1, y) - angle(x - 1, y), gy = angle(x, y + 1) - angle(x, y - 1);
      const int sx = std::abs(gx) >= std::abs(gy) ? 1 : 0, sy = 1 - sx;
      if (c < f.aov(x + sx, y + sy, 0) || c < f.aov(x - sx, y - sy, 0)) continue;
      const double a = angle(x, y), step = 0.5 * std::max(std::abs(gx), std::abs(gy));
      if (a < 2 * step || step <= 0) continue;  // at the light's own point the stripes close up
      const double k = std::round(a / spacing);
      EXPECT_LE(std::abs(a - k * spacing), step) << x << "," << y << ": " << core::degrees(a) << " deg";
      ++peaks;
    }
  EXPECT_GT(peaks, 100);
}

TEST(CpuRenderer, TessellatedSphereMatchesAnalyticSphereInside) {
  RenderSettings s = ortho_sphere_settings(96);
  s.shading = *core::preset("visualization");  // wide, smooth stripes: small normal errors stay small
  const Frame exact = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  geom::Scene mesh_scene;
  mesh_scene.meshes.push_back(geom::tessellate_sphere(Vec3{0}, 1.0, 256, 512));
  const Frame mesh = make_renderer("cpu")->render(mesh_scene, s);
  double sum = 0, worst = 0;
  int n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (exact.aov(x, y, 5) == 0 || mesh.aov(x, y, 5) == 0) continue;
      if (exact.aov(x, y, 4) < 0.3f) continue;  // near the rim the facets' positions differ most
      const double d = std::abs(exact.aov(x, y, 0) - mesh.aov(x, y, 0));
      sum += d, worst = std::max(worst, d), ++n;
    }
  // 256 x 512 quads: interpolated normals deviate by under 1e-4 rad, so with a 6-degree
  // Gaussian s_c changes by under ~1e-3.
  EXPECT_LT(sum / n, 2e-3);
  EXPECT_LT(worst, 1e-2);
}

TEST(CpuRenderer, FlatNormalsShowTheFacets) {
  RenderSettings s = ortho_sphere_settings(64);
  geom::Scene scene;
  scene.meshes.push_back(geom::tessellate_sphere(Vec3{0}, 1.0, 8, 16));
  s.flat_normals = true;
  const Frame flat = make_renderer("cpu")->render(scene, s);
  s.flat_normals = false;
  const Frame smooth = make_renderer("cpu")->render(scene, s);
  double diff = 0;
  for (std::size_t i = 0; i < flat.aov_data.size(); ++i) diff += std::abs(flat.aov_data[i] - smooth.aov_data[i]);
  EXPECT_GT(diff, 10.0);
}

TEST(CpuRenderer, SupersamplingAveragesAndKeepsCentreSampleAovs) {
  RenderSettings s = ortho_sphere_settings(32);
  const Frame one = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  s.spp = 16;
  const Frame many = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  EXPECT_EQ(one.aov_data, many.aov_data);  // AOVs come from the centre sample
  // A rim pixel mixes sphere and background.
  int mixed = 0;
  for (std::size_t i = 0; i < many.rgb.size(); ++i) mixed += std::abs(many.rgb[i] - one.rgb[i]) > 0.05f;
  EXPECT_GT(mixed, 10);
}

TEST(CpuRenderer, ReportsProgressUpToCompletion) {
  RenderSettings s = ortho_sphere_settings(40);
  std::atomic<int> calls{0};
  std::atomic<double> last{0};
  s.progress = [&](double f) {
    ++calls;
    double prev = last.load();
    while (f > prev && !last.compare_exchange_weak(prev, f)) {}
  };
  (void)make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  EXPECT_GT(calls.load(), 0);
  EXPECT_DOUBLE_EQ(last.load(), 1.0);
}

TEST(CpuRenderer, RejectsInvalidSettingsAndUnknownBackend) {
  RenderSettings s = ortho_sphere_settings(16);
  s.light.direction = Vec3{0};
  EXPECT_THROW((void)make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s), std::runtime_error);
  EXPECT_THROW((void)make_renderer("vulkan"), std::runtime_error);
}

TEST(RenderSettings, FrameBudgetAndSizes) {
  RenderSettings s;
  s.width = 100000, s.height = 100000;
  EXPECT_NE(validate(s).find("budget"), std::string::npos);
  s.width = 0;
  EXPECT_NE(validate(s).find("positive"), std::string::npos);
  s = RenderSettings{};
  s.spp = 0;
  EXPECT_NE(validate(s).find("samples per pixel"), std::string::npos);
  EXPECT_EQ(validate(RenderSettings{}), "");
}

}  // namespace
}  // namespace cs::render
