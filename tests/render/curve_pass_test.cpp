// Curves on the cpu backend against the spec's Eq. 7 evaluated here: every pixel a ribbon
// covers has s_c = g_c(arccos(R.V)) for the tangent it reports, and surfaces hide curves.
#include <cs/core/presets.h>
#include <cs/geom/sphere.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "support/reference_model.h"

namespace cs::render {
namespace {

RenderSettings ortho_settings() {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.camera.projection = geom::Projection::Orthographic;
  s.camera.eye = {0, 0, 5};
  s.camera.view_height = 3;
  s.light.direction = {0.4, 0.6, 1};
  s.shading = *core::preset("default");
  s.aovs = {Aov::SC, Aov::Mask, Aov::NX, Aov::NY, Aov::NZ, Aov::Alpha};
  s.curve_width_px = 3;
  return s;
}

// A helix about y: its tangent turns, so alpha (and s_c) vary along it.
std::vector<core::Vec3> helix() {
  std::vector<core::Vec3> c;
  for (int i = 0; i <= 400; ++i) {
    const double t = 6.0 * i / 400;
    c.push_back({0.9 * std::cos(2 * t), -1.2 + 0.4 * t, 0.9 * std::sin(2 * t)});
  }
  return c;
}

TEST(CurvePass, ScEqualsEq7ForTheReportedTangent) {
  geom::Scene scene;
  scene.curves.push_back(helix());
  const RenderSettings s = ortho_settings();
  const Frame f = make_renderer("cpu")->render(scene, s);
  // Camera space light, orthographic view: V = +z everywhere, L as given.
  const test::V3 l = test::ref_unit({0.4, 0.6, 1}), v{0, 0, 1};
  int covered = 0;
  double alpha_min = 10, alpha_max = -1;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (f.aov(x, y, 1) == 0) continue;
      ++covered;
      const test::V3 t{f.aov(x, y, 2), f.aov(x, y, 3), f.aov(x, y, 4)};
      const double lt = test::ref_dot(l, t), vt = test::ref_dot(v, t);
      const double rv = std::sqrt(std::max(0.0, 1 - lt * lt)) * std::sqrt(std::max(0.0, 1 - vt * vt)) - lt * vt;
      const double alpha = std::acos(std::clamp(rv, -1.0, 1.0));
      EXPECT_NEAR(f.aov(x, y, 5), alpha, 1e-4) << x << "," << y;  // float storage of T
      EXPECT_NEAR(f.aov(x, y, 0), test::ref_mapping(s.shading.cycle.g, alpha), 5e-3) << x << "," << y;
      alpha_min = std::min(alpha_min, alpha);
      alpha_max = std::max(alpha_max, alpha);
    }
  EXPECT_GT(covered, 500);  // about 1.9 turns, 3 px wide
  EXPECT_GT(alpha_max - alpha_min, 1.0);  // the helix sweeps many maxima
}

TEST(CurvePass, SurfacesInFrontHideCurvesAndCurvesInFrontShow) {
  // A line along x through the centre of the unit sphere's disc: inside the disc it runs
  // behind the sphere (z = -2) in one scene and in front of it (z = 2) in the other.
  RenderSettings s = ortho_settings();
  for (double z : {-2.0, 2.0}) {
    geom::Scene scene;
    scene.surfaces.push_back(std::make_shared<geom::Sphere>(core::Vec3{0}, 1.0));
    scene.curves.push_back({{-1.8, 0, z}, {1.8, 0, z}});
    s.aovs = {Aov::Depth};
    const Frame f = make_renderer("cpu")->render(scene, s);
    const int row = s.height / 2;
    // At the disc's centre the depth is the sphere's (5 - 1 = 4) or the line's (5 - z).
    EXPECT_NEAR(f.aov(s.width / 2, row, 0), z < 0 ? 4.0 : 5 - z, 1e-3) << z;
    // Outside the disc the line shows either way.
    EXPECT_NEAR(f.aov(12, row, 0), 5 - z, 1e-4) << z;
  }
}

// A scene for halos: a near line along x (z = 1), a far one along y (z = -1, 2 behind) and a
// close one along y at x = 0.5 (z = 0.98, within the halo gap of the near one).
geom::Scene halo_scene() {
  geom::Scene scene;
  scene.curves.push_back({{-1.4, 0, 1}, {1.4, 0, 1}});
  scene.curves.push_back({{0, -1.4, -1}, {0, 1.4, -1}});
  scene.curves.push_back({{0.5, -1.4, 0.98}, {0.5, 1.4, 0.98}});
  return scene;
}

TEST(CurvePass, HalosHideCurvesBehindAndSpareCurvesAtTheSameDepth) {
  RenderSettings s = ortho_settings();
  s.curve_width_px = 4;
  s.aovs = {Aov::Mask};
  const geom::Scene scene = halo_scene();
  const double pixel = s.camera.view_height / s.height;
  const int centre_row = s.height / 2;
  const int row = centre_row - 4;  // 4 px from the near line's centre: in its halo band
  const int far_column = s.width / 2, close_column = static_cast<int>(std::lround(s.width / 2 + 0.5 / pixel - 0.5));
  const auto colour = [&](const Frame& f, int x, int y) { return f.rgb[f.pixel(x, y) * 3 + 1]; };
  const Frame plain = make_renderer("cpu")->render(scene, s);
  s.curve_halo_px = 3;
  const Frame halos = make_renderer("cpu")->render(scene, s);
  const float background = static_cast<float>(s.background.g);
  // Without halos both lines across show there; with them the far one gives way to the
  // background, the close one stays.
  EXPECT_GT(colour(plain, far_column, row), background + 0.1f);
  EXPECT_NEAR(colour(halos, far_column, row), background, 1e-6);
  EXPECT_NEAR(colour(halos, close_column, row), colour(plain, close_column, row), 1e-6);
  EXPECT_GT(colour(halos, close_column, row), background + 0.1f);
  // Beyond the band the far line shows again. The hidden line leaves no AOVs: the pixel
  // reads as background there, as its colour does (a halo writes none of its own).
  EXPECT_GT(colour(halos, far_column, centre_row - 8), background + 0.1f);
  EXPECT_EQ(plain.aov(far_column, row, 0), 1.0f);
  EXPECT_EQ(halos.aov(far_column, row, 0), 0.0f);
  // A gap wider than the depth difference spares the far line too.
  s.curve_halo_gap = 3;
  const Frame wide = make_renderer("cpu")->render(scene, s);
  EXPECT_NEAR(colour(wide, far_column, row), colour(plain, far_column, row), 1e-6);
}

TEST(CurvePass, PointColoursTintTheBaseColourAsTintedModels) {
  // A curve coloured red at one end and blue at the other: at its middle, the tint is their
  // mean, and the pixel is what a model tinted by that colour gives for the same tangent.
  RenderSettings s = ortho_settings();
  s.curve_width_px = 5;
  s.aovs = {Aov::NX, Aov::NY, Aov::NZ};
  geom::Scene scene;
  scene.curves.push_back({{-1.4, -0.3, 0}, {0, 0.1, 0}, {1.4, 0.6, 0}});
  scene.curve_colours.push_back({{1, 0.2, 0.2}, {0.6, 0.4, 0.6}, {0.2, 0.2, 1}});
  const Frame f = make_renderer("cpu")->render(scene, s);
  const geom::CameraFrame cf = geom::camera_frame(s.camera);
  const core::Vec3 light = glm::normalize(s.light.direction);
  int checked = 0;
  for (int x = 10; x < s.width - 10; x += 7) {
    // The pixel on the centre line at this column (the curve is straight between points).
    const double wx = (x + 0.5 - s.width / 2.0) * s.camera.view_height / s.height;
    const double wy = wx < 0 ? -0.3 + 0.4 * (wx + 1.4) / 1.4 : 0.1 + 0.5 * wx / 1.4;
    const int y = static_cast<int>(std::floor(s.height / 2.0 - wy * s.height / s.camera.view_height));
    if (std::abs(wx) < 0.1 || std::abs(wx) > 1.35) continue;  // the corner (tangents blend) and beyond the ends
    const double u = wx < 0 ? (wx + 1.4) / 1.4 : wx / 1.4;
    const core::Rgb tint = wx < 0 ? (1 - u) * core::Rgb{1, 0.2, 0.2} + u * core::Rgb{0.6, 0.4, 0.6}
                                  : (1 - u) * core::Rgb{0.6, 0.4, 0.6} + u * core::Rgb{0.2, 0.2, 1};
    const core::Vec3 t{f.aov(x, y, 0), f.aov(x, y, 1), f.aov(x, y, 2)};
    const core::ShadingModel tinted(core::tinted(s.shading, tint), core::Eval::Direct);
    const core::Rgb want = tinted.shade_curve({t, light, cf.back, cf.up}).colour;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.rgb[f.pixel(x, y) * 3 + c], want[c], 0.02) << x << "," << y;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace cs::render
