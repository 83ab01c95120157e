// Curvature and draft on the cpu backend: the channels of an analytic torus against its
// closed form written out here, a torus mesh's interpolated jet-fit tensors against the
// same, and the maps' colours and automatic range.
#include <cs/core/analysis.h>
#include <cs/core/colour_map.h>
#include <cs/geom/torus.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace cs::render {
namespace {

constexpr double kMajor = 1.0, kMinor = 0.4;

RenderSettings torus_view(std::vector<Aov> aovs) {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.camera.eye = {0.4, -2.6, 1.9};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.aovs = std::move(aovs);
  return s;
}

geom::Scene analytic_torus() {
  geom::Scene s;
  s.surfaces.push_back(std::make_shared<geom::Torus>(kMajor, kMinor));
  return s;
}

// The torus' principal curvatures at a point of it: 1/r around the tube, and
// cos(v) / (R + r cos(v)) along the ring, cos(v) = (rho - R) / r.
std::pair<double, double> torus_k(const geom::Vec3& p) {
  const double rho = std::hypot(p.x, p.y), cos_v = (rho - kMajor) / kMinor;
  return {1 / kMinor, cos_v / (kMajor + kMinor * cos_v)};
}

TEST(SurfaceAnalysis, AnalyticTorusChannelsAreItsClosedForm) {
  const RenderSettings s = torus_view({Aov::Mask, Aov::Depth, Aov::K1, Aov::K2, Aov::Mean, Aov::Gauss, Aov::Radius,
                                       Aov::ShapeIndex, Aov::Curvedness, Aov::Dir1X, Aov::Dir1Y, Aov::Dir1Z});
  const Frame f = make_renderer("cpu")->render(analytic_torus(), s);
  const geom::CameraFrame cf = geom::camera_frame(s.camera);
  int n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (f.aov(x, y, 0) == 0) continue;
      const geom::Ray ray = geom::primary_ray(s.camera, cf, s.width, s.height, x + 0.5, y + 0.5);
      const geom::Vec3 p = ray.at(f.aov(x, y, 1) / glm::dot(ray.direction, -cf.back));
      const auto [k1, k2] = torus_k(p);
      const double tol = 2e-5;  // the depth channel is single precision: p is off by ~1e-7
      EXPECT_NEAR(f.aov(x, y, 2), k1, tol);
      EXPECT_NEAR(f.aov(x, y, 3), k2, tol);
      EXPECT_NEAR(f.aov(x, y, 4), 0.5 * (k1 + k2), tol);
      EXPECT_NEAR(f.aov(x, y, 5), k1 * k2, tol);
      EXPECT_NEAR(f.aov(x, y, 6), 1 / std::max(std::abs(k1), std::abs(k2)), tol);
      EXPECT_NEAR(f.aov(x, y, 7), 2 / core::kPi * std::atan((k1 + k2) / (k1 - k2)), tol);
      EXPECT_NEAR(f.aov(x, y, 8), std::sqrt((k1 * k1 + k2 * k2) / 2), tol);
      // k1's direction runs around the tube: normal to the ring's tangent (-y, x, 0).
      const geom::Vec3 d1{f.aov(x, y, 9), f.aov(x, y, 10), f.aov(x, y, 11)};
      EXPECT_NEAR(glm::length(d1), 1.0, 1e-6);
      EXPECT_NEAR(glm::dot(d1, glm::normalize(geom::Vec3{-p.y, p.x, 0})), 0.0, 1e-4);
      ++n;
    }
  EXPECT_GT(n, 6000);
}

TEST(SurfaceAnalysis, TorusMeshTensorsInterpolateToTheClosedForm) {
  const RenderSettings s = torus_view({Aov::Mask, Aov::K1, Aov::K2});
  geom::Scene mesh;
  mesh.meshes.push_back(geom::tessellate_torus(kMajor, kMinor, 200, 80));  // 32,000 triangles
  const Frame est = make_renderer("cpu")->render(mesh, s);
  const Frame exact = make_renderer("cpu")->render(analytic_torus(), s);
  std::vector<double> err;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (est.aov(x, y, 0) == 0 || exact.aov(x, y, 0) == 0) continue;
      // Relative to the largest curvature, 1/r.
      err.push_back(std::max(std::abs(est.aov(x, y, 1) - exact.aov(x, y, 1)),
                             std::abs(est.aov(x, y, 2) - exact.aov(x, y, 2))) * kMinor);
    }
  ASSERT_GT(err.size(), 6000u);
  std::sort(err.begin(), err.end());
  // The vertex estimates are within 0.7% here (p95; geom's MeshCurvature test); linear
  // interpolation of the smooth tensor field adds only a second-order error across a
  // triangle (edges of 0.03), so the pixels stay near the vertices' error. Measured: median
  // 0.56%, p99 0.70%; with the barycentric weights swapped, p99 2.9%.
  const double median = err[err.size() / 2], p99 = err[err.size() * 99 / 100];
  EXPECT_LT(median, 0.0075) << "p99 " << p99;
  EXPECT_LT(p99, 0.01) << "median " << median;
}

TEST(SurfaceAnalysis, CurvatureMapColoursItsValuesOverItsRange) {
  RenderSettings s = torus_view({Aov::Mask, Aov::Mean});
  s.analysis.kind = core::AnalysisKind::Curvature;
  s.analysis.quantity = core::CurvatureQuantity::Mean;
  const Frame automatic = make_renderer("cpu")->render(analytic_torus(), s);
  // The automatic range is the percentiles of what the image shows.
  std::vector<double> values;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (automatic.aov(x, y, 0) != 0) values.push_back(automatic.aov(x, y, 1));
  ASSERT_TRUE(automatic.analysis_range);
  // numpy's percentile (linear between order statistics), written out here, made
  // symmetric about 0 (mean curvature is signed).
  std::sort(values.begin(), values.end());
  const auto percentile = [&](double q) {
    const double rank = q / 100 * static_cast<double>(values.size() - 1);
    const auto i = static_cast<std::size_t>(rank);
    return values[i] + (rank - static_cast<double>(i)) * (values[std::min(i + 1, values.size() - 1)] - values[i]);
  };
  const double extent = std::max(std::abs(percentile(2)), std::abs(percentile(98)));
  EXPECT_NEAR(automatic.analysis_range->first, -extent, 1e-6);
  EXPECT_NEAR(automatic.analysis_range->second, extent, 1e-6);

  s.analysis.range = std::pair{-1.0, 2.0};
  s.aovs = {Aov::Mask, Aov::Mean, Aov::NdotL};
  const Frame f = make_renderer("cpu")->render(analytic_torus(), s);
  EXPECT_EQ(f.analysis_range, s.analysis.range);
  const core::ColourMap cw = *core::ColourMap::named("cool-warm");
  int n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t p = f.pixel(x, y);
      const core::Rgb got{f.rgb[3 * p], f.rgb[3 * p + 1], f.rgb[3 * p + 2]};
      if (f.aov(x, y, 0) == 0) {
        EXPECT_LT(glm::distance(got, s.background), 1e-6);
        continue;
      }
      // The map's colour of the pixel's value under the grey light 0.55 + 0.45 max(0, N.L),
      // all written out here (float rounding: 1e-5).
      const double shade = 0.55 + 0.45 * std::max(0.0, static_cast<double>(f.aov(x, y, 2)));
      const core::Rgb want = shade * cw.at((f.aov(x, y, 1) + 1.0) / 3.0);
      EXPECT_NEAR(glm::distance(got, want), 0.0, 1e-5);
      ++n;
    }
  EXPECT_GT(n, 6000);
}

TEST(SurfaceAnalysis, DraftFollowsThePullAndDefaultsToTheViewsUp) {
  RenderSettings s = torus_view({Aov::Mask, Aov::Draft, Aov::NX, Aov::NY, Aov::NZ});
  const auto check = [&](const geom::Vec3& pull) {
    const Frame f = make_renderer("cpu")->render(analytic_torus(), s);
    int n = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (f.aov(x, y, 0) == 0) continue;
        // The outward normal: the torus is seen from outside everywhere in this view,
        // so the viewer-facing normal channel is the outward one.
        const geom::Vec3 n_out{f.aov(x, y, 2), f.aov(x, y, 3), f.aov(x, y, 4)};
        // Compared as sines: asin is ill-conditioned near 90 degrees for a float normal.
        EXPECT_NEAR(std::sin(core::radians(f.aov(x, y, 1))), glm::dot(n_out, glm::normalize(pull)), 1e-6);
        ++n;
      }
    EXPECT_GT(n, 6000);
  };
  check(s.camera.up);
  s.analysis.pull = geom::Vec3{1, 0, 1};
  check({1, 0, 1});
}

}  // namespace
}  // namespace cs::render
