// Volumes on the cpu backend: the isosurface of the sphere's distance field, rendered with
// its gradient as normal, against the exact analytic sphere at the same camera: the normal
// AOVs agree with the analytic normal, and s_c with core's value for it.
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/sphere.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cs::render {
namespace {

TEST(VolumeRender, SphereDistanceFieldIsosurfaceMatchesTheAnalyticSphere) {
  const geom::Scene volume = *geom::builtin_scene("sphere-sdf");
  geom::Scene exact;
  exact.surfaces.push_back(std::make_shared<geom::Sphere>());
  for (const char* preset : {"default", "hatched", "fig8b"}) {
    RenderSettings s;
    s.width = 120, s.height = 90;
    s.camera.eye = {0.6, -1.2, 3.2};
    s.shading = *core::preset(preset);
    s.aovs = {Aov::SC, Aov::Mask, Aov::NX, Aov::NY, Aov::NZ};
    const Frame a = make_renderer("cpu")->render(volume, s);
    const Frame b = make_renderer("cpu")->render(exact, s);
    int both = 0, bad_normal = 0, bad_sc = 0;
    double sc_sum = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (a.aov(x, y, 1) < 1 || b.aov(x, y, 1) < 1) continue;
        ++both;
        const double dot = a.aov(x, y, 2) * b.aov(x, y, 2) + a.aov(x, y, 3) * b.aov(x, y, 3) + a.aov(x, y, 4) * b.aov(x, y, 4);
        bad_normal += std::acos(std::min(1.0, dot)) > 0.02;  // radians
        const double d = std::abs(a.aov(x, y, 0) - b.aov(x, y, 0));
        sc_sum += d;
        bad_sc += d > 0.1;
      }
    EXPECT_GT(both, 2500) << preset;
    // Normals within 0.02 rad (the gradient of a 64^3 trilinear field) but at the rim,
    // where a ray grazes the surface and lands a little apart on the two.
    EXPECT_LT(bad_normal, both / 50) << preset;
    EXPECT_LT(sc_sum / both, 0.02) << preset << ": mean s_c difference";
    EXPECT_LT(bad_sc, both / 25) << preset;
  }
}

// A box [0, 10]^3 of unit voxels holding f(i, j, k), seen orthographically from above.
geom::Scene box_volume(double (*f)(int, int, int), geom::VolumeMode mode, const geom::TransferFunction& tf, double step) {
  std::vector<float> v;
  for (int k = 0; k <= 10; ++k)
    for (int j = 0; j <= 10; ++j)
      for (int i = 0; i <= 10; ++i) v.push_back(static_cast<float>(f(i, j, k)));
  geom::VolumeObject o;
  o.volume = std::make_shared<geom::ScalarVolume>(glm::ivec3(11), std::move(v), glm::dmat4(1.0), "box");
  o.mode = mode;
  o.transfer = std::make_shared<geom::TransferFunction>(tf);
  o.step = step;
  geom::Scene scene;
  scene.volumes.push_back(o);
  return scene;
}

RenderSettings top_view() {
  RenderSettings s;
  s.width = 60, s.height = 60;
  s.camera.projection = geom::Projection::Orthographic;
  s.camera.eye = {5, 5, 30};
  s.camera.target = {5, 5, 0};
  s.camera.up = {0, 1, 0};
  s.camera.view_height = 12;
  s.shading = *core::preset("default");
  return s;
}

TEST(VolumeRender, DirectVolumeRenderingFollowsBeerLambertAtAnyStep) {
  // Constant value, white, opacity 0.1 a voxel: through 10 voxels the opacity is
  // 1 - 0.9^10 whatever the step (within one step's share, where the sampling starts).
  const double alpha = 0.1;
  const geom::TransferFunction tf({{0, {1, 1, 1}, alpha}, {1, {1, 1, 1}, alpha}}, 0, 2);
  const auto one = [](int, int, int) { return 1.0; };
  const RenderSettings s = top_view();
  const double expected = 1 - std::pow(1 - alpha, 10.0);
  for (const double step : {0.5, 0.1}) {
    const Frame f = make_renderer("cpu")->render(box_volume(one, geom::VolumeMode::Dvr, tf, step), s);
    const float g = f.rgb[f.pixel(30, 30) * 3 + 1];
    const double want = expected + (1 - expected) * s.background.g;
    EXPECT_NEAR(g, want, 1 - std::pow(1 - alpha, step)) << "step " << step;
  }
  // A surface inside the volume ends the ray there: 3 voxels of volume over the sphere's top.
  geom::Scene with_sphere = box_volume(one, geom::VolumeMode::Dvr, tf, 0.1);
  with_sphere.surfaces.push_back(std::make_shared<geom::Sphere>(core::Vec3{5, 5, 5}, 2.0));
  geom::Scene sphere_alone;
  sphere_alone.surfaces = with_sphere.surfaces;
  const Frame both = make_renderer("cpu")->render(with_sphere, s);
  const Frame alone = make_renderer("cpu")->render(sphere_alone, s);
  const double a3 = 1 - std::pow(1 - alpha, 3.0);
  const std::size_t centre = both.pixel(30, 30) * 3 + 1;
  EXPECT_NEAR(both.rgb[centre], a3 + (1 - a3) * alone.rgb[centre], 0.01);
}

TEST(VolumeRender, CurvesInsideAVolumeAreSeenThroughTheVolumeInFrontOfThem) {
  // A white volume of opacity 0.1 a voxel, seen from above through 10 voxels; a line at
  // depth k = 7 (3 voxels below the top) lies under 3 voxels of volume, one above the box
  // under none. Each line's pixel is the volume in front of it over the line's colour.
  const double alpha = 0.1;
  const geom::TransferFunction tf({{0, {1, 1, 1}, alpha}, {1, {1, 1, 1}, alpha}}, 0, 2);
  const auto one = [](int, int, int) { return 1.0; };
  RenderSettings s = top_view();
  s.curve_width_px = 4;
  s.background = core::Rgb{0};
  s.shading = *core::preset("phong");
  for (const double z : {7.0, 12.0}) {
    geom::Scene scene = box_volume(one, geom::VolumeMode::Dvr, tf, 0.1);
    scene.curves.push_back({{-2, 5, z}, {12, 5, z}});
    geom::Scene line_alone;
    line_alone.curves = scene.curves;
    const Frame both = make_renderer("cpu")->render(scene, s), alone = make_renderer("cpu")->render(line_alone, s);
    const std::size_t on_line = both.pixel(30, 30) * 3 + 1;
    const double a = 1 - std::pow(1 - alpha, std::clamp(10.0 - z, 0.0, 10.0));  // the volume in front
    ASSERT_GT(alone.rgb[on_line], 0.2f) << "the line is lit";
    EXPECT_NEAR(both.rgb[on_line], a + (1 - a) * alone.rgb[on_line], 0.02) << "line at z = " << z;
  }
}

TEST(VolumeRender, MaximumIntensityProjectionIsTheMaximumAlongEachRay) {
  // f = i k / 10: along a vertical ray at x = i the largest value is i (at k = 10); grey over
  // the window [0, 10] shows it as i / 10, blended by maximum with the background.
  const auto ramp = [](int i, int, int k) { return i * k / 10.0; };
  const RenderSettings s = top_view();
  const Frame f = make_renderer("cpu")->render(box_volume(ramp, geom::VolumeMode::Mip, *geom::TransferFunction::preset("grey", 0, 10), 0.5), s);
  const double pixel = s.camera.view_height / s.height;
  for (const int column : {10, 25, 40, 52}) {
    const double x = 5 + (column + 0.5 - s.width / 2.0) * pixel;
    const double want = std::max(s.background.g, x / 10);
    EXPECT_NEAR(f.rgb[f.pixel(column, 30) * 3 + 1], want, 1e-3) << column;
  }
}

TEST(VolumeRender, SamplesAreShadedWhereTheGradientIsStrongAndLeftAsTheirColourWhereNot) {
  // f = k (a ramp up the view axis, gradient 1 a voxel over a window of 10: 0.1 per voxel).
  // Shaded, a white sample takes the model's colour for the gradient's normal; with the ramp
  // raised above that gradient it keeps its transfer colour.
  const geom::TransferFunction tf({{0, {1, 1, 1}, 0.2}, {1, {1, 1, 1}, 0.2}}, 0, 10);
  const auto ramp = [](int, int, int k) { return static_cast<double>(k); };
  RenderSettings s = top_view();
  s.light.direction = {1, 0, 0.15};  // grazing the samples' normal (0, 0, 1): shading darkens them
  geom::Scene shaded = box_volume(ramp, geom::VolumeMode::Dvr, tf, 0.5);
  geom::Scene flat = shaded;
  flat.volumes[0].gradient_lo = 1, flat.volumes[0].gradient_hi = 2;  // above 0.1: never shaded
  const Frame a = make_renderer("cpu")->render(shaded, s), b = make_renderer("cpu")->render(flat, s);
  const double opaque = 1 - std::pow(1 - 0.2, 10.0);
  const std::size_t centre = a.pixel(30, 30) * 3 + 1;
  EXPECT_NEAR(b.rgb[centre], opaque + (1 - opaque) * s.background.g, 0.03);  // white, unshaded
  EXPECT_GT(std::abs(a.rgb[centre] - b.rgb[centre]), 0.05);                   // the shading shows
}

}  // namespace
}  // namespace cs::render
