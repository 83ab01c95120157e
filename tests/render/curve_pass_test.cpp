// Curves on the cpu backend against the spec's Eq. 7 evaluated here: every pixel a ribbon
// covers has s_c = g_c(arccos(R.V)) for the tangent it reports, and surfaces hide curves.
#include <cs/core/presets.h>
#include <cs/geom/sphere.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

// The helix's analytic point and unit tangent at parameter t (the polyline samples it).
test::V3 helix_point(double t) { return {0.9 * std::cos(2 * t), -1.2 + 0.4 * t, 0.9 * std::sin(2 * t)}; }
test::V3 helix_tangent(double t) { return test::ref_unit({-1.8 * std::sin(2 * t), 0.4, 1.8 * std::cos(2 * t)}); }

// alpha = arccos(R.V) of a line with unit tangent t (Eq. 7's maximum over the normals).
double line_alpha(const test::V3& l, const test::V3& v, const test::V3& t) {
  const double lt = test::ref_dot(l, t), vt = test::ref_dot(v, t);
  const double rv = std::sqrt(std::max(0.0, 1 - lt * lt)) * std::sqrt(std::max(0.0, 1 - vt * vt)) - lt * vt;
  return std::acos(std::clamp(rv, -1.0, 1.0));
}

TEST(CurvePass, ScEqualsEq7ForTheHelixTangent) {
  geom::Scene scene;
  scene.curves.push_back(helix());
  RenderSettings s = ortho_settings();
  s.aa = false;  // the unfiltered g_c (CurveAntialiasing below checks the filtered levels)
  s.aovs.push_back(Aov::Depth);  // channel 6
  const Frame f = make_renderer("cpu")->render(scene, s);
  // Camera space light, orthographic view: V = +z everywhere, L as given.
  const test::V3 l = test::ref_unit({0.4, 0.6, 1}), v{0, 0, 1};
  // The renderer's tangent is the polyline's (central differences of 401 samples, dt =
  // 0.015), blended linearly along each segment; the tangent turns by kappa ds per segment,
  // kappa = 0.9 * 4 / 3.4 and ds = sqrt(3.4) dt: 0.029 rad. Where segments overlap on screen
  // (the joints, the steep parts) the fragment is the segment that wins the tube ranking,
  // which may be the neighbour of the one at the pixel's foot: one segment's turn, plus up
  // to half of one from the blend, 1.5 kappa ds = 0.044 rad (measured 0.033).
  const double tangent_bound = 1.5 * (0.9 * 4 / 3.4) * std::sqrt(3.4) * 0.015;
  // alpha = pi - (angle(L, T) + angle(V, T)) (folded): each angle moves by at most T's.
  const double alpha_bound = 2 * tangent_bound;
  int covered = 0, on_tube = 0;
  double alpha_min = 10, alpha_max = -1, worst_tangent = 0, worst_alpha = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (f.aov(x, y, 1) == 0) continue;
      ++covered;
      // The pixel's world point: its centre on the image plane at the fragment's depth; the
      // helix parameter it shows, that of the nearest point on the analytic helix (a fine
      // search, then a refinement).
      const test::V3 p{(x + 0.5 - s.width / 2.0) * s.camera.view_height / s.height,
                       (s.height / 2.0 - y - 0.5) * s.camera.view_height / s.height, 5.0 - f.aov(x, y, 6)};
      const auto dist2 = [&](double ti) {
        const test::V3 d = test::ref_sub(helix_point(ti), p);
        return test::ref_dot(d, d);
      };
      double t = 0, best = INFINITY;
      for (int i = 0; i <= 60000; ++i)
        if (const double di = dist2(6.0 * i / 60000); di < best) best = di, t = 6.0 * i / 60000;
      for (double h = 1e-4; h > 1e-10; h *= 0.5)
        for (const double c : {t - h, t + h})
          if (c >= 0 && c <= 6 && dist2(c) < best) best = dist2(c), t = c;
      ASSERT_LT(std::sqrt(best), 2.5 * s.camera.view_height / s.height) << x << "," << y << ": not on the helix";
      if (t < 0.02 || t > 5.98) continue;  // the ends: one-sided tangents and capped ribbons
      ++on_tube;
      const test::V3 ta = helix_tangent(t);
      const test::V3 tr = test::ref_unit({f.aov(x, y, 2), f.aov(x, y, 3), f.aov(x, y, 4)});
      const double turn = std::acos(std::min(1.0, std::abs(test::ref_dot(ta, tr))));
      worst_tangent = std::max(worst_tangent, turn);
      EXPECT_LE(turn, tangent_bound) << x << "," << y << " t " << t;
      // Eq. 7 for the tangent the renderer reports, as tightly as float storage allows
      // (T in float: ~1e-7 rad, times slopes up to 35/rad for a 1-degree Gaussian).
      EXPECT_NEAR(f.aov(x, y, 5), line_alpha(l, v, tr), 1e-4) << x << "," << y;
      EXPECT_NEAR(f.aov(x, y, 0), test::ref_mapping(s.shading.cycle.g, line_alpha(l, v, tr)), 5e-3) << x << "," << y;
      const double alpha = line_alpha(l, v, ta);
      worst_alpha = std::max(worst_alpha, std::abs(f.aov(x, y, 5) - alpha));
      EXPECT_NEAR(f.aov(x, y, 5), alpha, alpha_bound) << x << "," << y;
      // s_c = g_c(alpha') for some alpha' within alpha_bound of alpha: within g_c's range
      // over that interval (plus float storage).
      double lo = INFINITY, hi = -INFINITY;
      for (int k = -50; k <= 50; ++k) {
        const double gk = test::ref_mapping(s.shading.cycle.g, alpha + k * alpha_bound / 50);
        lo = std::min(lo, gk), hi = std::max(hi, gk);
      }
      // The 1/50 grid of the interval misses g_c's extremes by at most its slope (35/rad for
      // a 1-degree Gaussian) times alpha_bound / 100, and float storage adds 1e-6.
      const double slack = 35 * alpha_bound / 100 + 1e-6;
      EXPECT_GE(f.aov(x, y, 0), lo - slack) << x << "," << y;
      EXPECT_LE(f.aov(x, y, 0), hi + slack) << x << "," << y;
      alpha_min = std::min(alpha_min, alpha);
      alpha_max = std::max(alpha_max, alpha);
    }
  std::printf("helix: %d pixels, worst tangent %.2e rad (bound %.2e), worst alpha %.2e (bound %.2e)\n", covered,
              worst_tangent, tangent_bound, worst_alpha, alpha_bound);
  EXPECT_GT(covered, 500);  // about 1.9 turns, 3 px wide
  EXPECT_GT(on_tube, covered * 9 / 10);  // all but the ends' pixels are checked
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

TEST(CurvePass, CurveAntialiasingTakesTheLevelFromTheArgumentsRateAlongTheCurve) {
  // A circle in the image plane, its tangent turning through some 23 maxima of g_c a turn.
  // Each pixel's s_c must be core's g_c at the level that the rate of alpha per pixel along
  // the curve gives (spec section 4), the rate evaluated here in closed form: alpha =
  // asin(|L.T|) for V perpendicular to T, T = (-sin t, cos t, 0), and a pixel is 1/R of t.
  geom::Scene scene;
  std::vector<core::Vec3> circle;
  for (int i = 0; i <= 3000; ++i) {
    const double t = 2 * core::kPi * i / 3000;
    circle.push_back({std::cos(t), std::sin(t), 0});
  }
  scene.curves.push_back(circle);
  for (const double radius_px : {12.0, 60.0}) {
    RenderSettings s = ortho_settings();
    s.camera.view_height = s.height / radius_px;  // the circle's radius is 1
    s.shading.cycle.g.spacing = core::radians(6);
    s.curve_width_px = 3;
    s.aovs = {Aov::SC, Aov::Mask, Aov::NX, Aov::NY};
    const Frame f = make_renderer("cpu")->render(scene, s);
    const core::ShadingModel model(s.shading, core::Eval::Direct);
    const core::Vec3 l = glm::normalize(s.light.direction);
    const auto alpha_at = [&](double t) {
      return std::asin(std::min(1.0, std::abs(glm::dot(l, core::Vec3{-std::sin(t), std::cos(t), 0}))));
    };
    int checked = 0, telling = 0;
    double deepest = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (f.aov(x, y, 1) < 1) continue;
        const double t = std::atan2(-f.aov(x, y, 2), f.aov(x, y, 3));  // from the tangent
        const double lt = std::abs(glm::dot(l, core::Vec3{-std::sin(t), std::cos(t), 0}));
        if (lt < 0.08 || lt > 0.97 * std::hypot(l.x, l.y)) continue;  // alpha's kink and its turning points
        const double rate = std::abs(alpha_at(t + 1e-4) - alpha_at(t - 1e-4)) / 2e-4 / radius_px;
        const double level = core::level_from_rate(s.shading.cycle.g, rate, s.aa_min_spacing_px);
        deepest = std::max(deepest, level);
        EXPECT_NEAR(f.aov(x, y, 0), model.cycle_value(alpha_at(t), level).sum, 0.03) << radius_px << " " << x << "," << y;
        ++checked;
        // Pixels where the filtered value stands off the unfiltered one by more than 0.1,
        // over three times the 0.03 above: there the check tells the two apart.
        telling += std::abs(model.cycle_value(alpha_at(t), level).sum - model.cycle_value(alpha_at(t), 0).sum) > 0.1;
      }
    EXPECT_GT(checked, 30) << radius_px;
    // Far away the stripes crowd (3 px apart): filtered; near they lie 16 px apart: not.
    std::printf("radius %.0f px: %d pixels checked, %d of them tell filtered from unfiltered\n", radius_px, checked, telling);
    if (radius_px < 20) {
      EXPECT_GT(deepest, 1.0);
      EXPECT_GE(telling, 30) << radius_px;
    } else {
      EXPECT_EQ(deepest, 0.0);
    }
  }
}

}  // namespace
}  // namespace cs::render
