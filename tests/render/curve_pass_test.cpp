// Curves on the cpu backend against the spec's Eq. 7 evaluated here: every pixel a ribbon
// covers has s_c = g_c(arccos(R.V)) for the tangent it reports, and surfaces hide curves.
#include <cs/core/presets.h>
#include <cs/geom/sphere.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace cs::render
