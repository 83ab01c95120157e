// Curvature and draft on the GL backend against the cpu backend: the channels of analytic
// surfaces (closed forms in GLSL) and of meshes (interpolated tensors), and the maps'
// colours and ranges. Needs an EGL context (CI: Mesa's llvmpipe).
#include <cs/core/analysis.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/torus.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/torus_behind_mesh.h"

namespace cs::render {
namespace {

RenderSettings view(const geom::Vec3& eye) {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.camera.eye = eye;
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.aovs = {Aov::Mask, Aov::K1, Aov::K2, Aov::Draft, Aov::Dir1X, Aov::Dir1Y, Aov::Dir1Z};
  return s;
}

struct Case {
  std::string name;
  geom::Scene scene;
  geom::Vec3 eye;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"torus", *geom::builtin_scene("torus"), {0.4, -2.6, 1.9}});
  c.push_back({"sphere", *geom::builtin_scene("sphere"), {0.3, -2.5, 1.5}});
  c.push_back({"heightfield", *geom::builtin_scene("heightfield"), {0.5, -3.5, 3.0}});
  c.push_back({"blend", *geom::builtin_scene("blend"), {-2.2, -2.6, 2.4}});
  geom::Scene mesh;
  mesh.meshes.push_back(geom::tessellate_torus(1.0, 0.4, 120, 48));
  c.push_back({"torus-mesh", std::move(mesh), {0.4, -2.6, 1.9}});
  return c;
}

// Pixels whose 3x3 neighbourhood is on the surface in both frames, with no jump of k1 in it (the blend's G1 arcs end in jumps: the float hit may land on either
// side): a silhouette pixel may be hit by one backend and missed by the other.
bool interior(const Frame& a, const Frame& b, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (a.aov(x + dx, y + dy, 0) == 0 || b.aov(x + dx, y + dy, 0) == 0) return false;
      if (a.aovs.size() > 2) {
        const double here = a.aov(x, y, 1), there = a.aov(x + dx, y + dy, 1);
        // 30%: far above the smooth change between neighbouring pixels (the height field's
        // curvature changes by ~10% a pixel here), far below the blend's jumps (0 to 1.9).
        if (std::abs(here - there) > 0.3 * std::max({std::abs(here), std::abs(there), 0.1})) return false;
      }
    }
  return true;
}

TEST(GlSurfaceAnalysis, ChannelsMatchTheCpuBackend) {
  auto gl = make_renderer("gl");
  auto cpu = make_renderer("cpu");
  for (const Case& c : cases()) {
    const RenderSettings s = view(c.eye);
    const Frame a = cpu->render(c.scene, s), b = gl->render(c.scene, s);
    int n = 0;
    double worst_k = 0, worst_draft = 0, worst_dir = 0;
    for (int y = 1; y + 1 < s.height; ++y)
      for (int x = 1; x + 1 < s.width; ++x) {
        if (!interior(a, b, x, y)) continue;
        ++n;
        // NaN on one side only is a failure (std::max would pass it by).
        for (std::size_t ch = 1; ch < a.aovs.size(); ++ch)
          EXPECT_EQ(std::isnan(a.aov(x, y, ch)), std::isnan(b.aov(x, y, ch))) << c.name << " channel " << ch;
        // Relative to the larger curvature, or 0.1 where the surface is (nearly) flat.
        const double scale = std::max({std::abs(double{a.aov(x, y, 1)}), std::abs(double{a.aov(x, y, 2)}), 0.1});
        for (std::size_t ch : {1u, 2u}) worst_k = std::max(worst_k, std::abs(a.aov(x, y, ch) - b.aov(x, y, ch)) / scale);
        // Draft as its sine: asin is ill-conditioned near 90 degrees for a float normal.
        worst_draft = std::max(worst_draft, std::abs(std::sin(core::radians(a.aov(x, y, 3))) -
                                                     std::sin(core::radians(b.aov(x, y, 3)))));
        // k1's direction up to sign where it is defined: k1 - k2 above 1% of the curvature
        // (at umbilics any direction is principal). The sphere's are compared too: both
        // backends take the same rule there, cross(axis, n).
        double dot = 0;
        for (std::size_t ch : {4u, 5u, 6u}) dot += a.aov(x, y, ch) * b.aov(x, y, ch);
        if (c.name == "sphere" || a.aov(x, y, 1) - a.aov(x, y, 2) > 0.01 * scale)
          worst_dir = std::max(worst_dir, 1 - std::abs(dot));
      }
    EXPECT_GT(n, 3000) << c.name;
    // float32 on the GPU against double on the cpu: hit points agree to ~1e-6 of the
    // scene, the curvatures to a few 1e-5 of their size (the height field's second
    // derivatives amplify its float rounding most).
    // The draft's sine is N.pull: the GL torus is sphere traced in float to 1e-6 (1 + t),
    // and at grazing incidence the hit moves along the ray by that over the cosine, the
    // normal with it (measured: 1.3e-4 on the torus, 1.3e-5 on the mesh, whose normal is
    // interpolated in float).
    EXPECT_LT(worst_k, 2e-4) << c.name;
    EXPECT_LT(worst_draft, 3e-4) << c.name << " k " << worst_k << " dir " << worst_dir;
    EXPECT_LT(worst_dir, 1e-4) << c.name;
  }
}

TEST(GlSurfaceAnalysis, MapsAndTheirRangesMatchTheCpuBackend) {
  auto gl = make_renderer("gl");
  auto cpu = make_renderer("cpu");
  for (const Case& c : cases()) {
    for (auto kind : {core::AnalysisKind::Curvature, core::AnalysisKind::Draft}) {
      RenderSettings s = view(c.eye);
      s.aovs = {Aov::Mask};
      s.analysis.kind = kind;
      s.analysis.quantity = core::CurvatureQuantity::Mean;
      const Frame a = cpu->render(c.scene, s), b = gl->render(c.scene, s);
      ASSERT_EQ(a.analysis_range.has_value(), kind == core::AnalysisKind::Curvature);
      ASSERT_EQ(b.analysis_range.has_value(), kind == core::AnalysisKind::Curvature);
      if (a.analysis_range) {
        const double width = a.analysis_range->second - a.analysis_range->first;
        EXPECT_NEAR(a.analysis_range->first, b.analysis_range->first, 1e-3 * width) << c.name;
        EXPECT_NEAR(a.analysis_range->second, b.analysis_range->second, 1e-3 * width) << c.name;
      }
      double worst = 0;
      int wx = 0, wy = 0;
      for (int y = 1; y + 1 < s.height; ++y)
        for (int x = 1; x + 1 < s.width; ++x) {
          if (!interior(a, b, x, y)) continue;
          for (int ch = 0; ch < 3; ++ch)
            if (const double d = std::abs(a.rgb[3 * a.pixel(x, y) + ch] - b.rgb[3 * b.pixel(x, y) + ch]); d > worst)
              worst = d, wx = x, wy = y;
        }
      // The same value through the same colour map: apart from float rounding of the value
      // (a few 1e-5 of the range, under 1/255 of a colour) and of the light (N.L in float).
      EXPECT_LT(worst, 2.0 / 255) << c.name << " " << core::to_string(kind) << " at " << wx << "," << wy;
    }
  }
}

TEST(GlSurfaceAnalysis, ExactSurfacesAreTakenAtTheVerticesAndInterpolated) {
  // A CAD part on gl: the B-rep's curvature at the vertices, interpolated; the cpu takes it
  // at every pixel. Between them: the tensor's interpolation error across a triangle.
  auto gl = make_renderer("gl");
  auto cpu = make_renderer("cpu");
  geom::Scene scene;
  scene.meshes.push_back(geom::tessellate_torus(1.0, 0.4, 120, 48));
  scene.exact_normals = std::make_shared<test::TorusBehindTheMesh>(scene.meshes[0]);
  const RenderSettings s = view({0.4, -2.6, 1.9});
  const Frame a = cpu->render(scene, s), b = gl->render(scene, s);
  std::vector<double> err;
  for (int y = 1; y + 1 < s.height; ++y)
    for (int x = 1; x + 1 < s.width; ++x) {
      if (!interior(a, b, x, y) || std::isnan(a.aov(x, y, 1)) || std::isnan(b.aov(x, y, 1))) continue;
      err.push_back(std::max(std::abs(a.aov(x, y, 1) - b.aov(x, y, 1)), std::abs(a.aov(x, y, 2) - b.aov(x, y, 2))) *
                    0.4);  // relative to 1/r
    }
  ASSERT_GT(err.size(), 3000u);
  std::sort(err.begin(), err.end());
  const double median = err[err.size() / 2], worst = err.back();
  // The vertices' tensors lie in their own tangent planes, tilted against the pixel's by up
  // to half the 7.5 degrees between neighbouring normals here: projected onto the pixel's
  // plane they lose up to sin^2(3.75 deg) = 0.4% of their size, a second-order error of
  // the interpolation (measured: median 0.35%, worst 0.5%; jet fits at this size ~2%).
  EXPECT_LT(median, 5e-3) << "worst " << worst;
  EXPECT_LT(worst, 1e-2) << "median " << median;
}

TEST(GlSurfaceAnalysis, CurvesAreDrawnOverTheMapAsOnTheCpu) {
  // A ring of field lines over the torus in a curvature map: both backends colour the map
  // first and draw the curves over it, so the curves change the same pixels the same way.
  auto gl = make_renderer("gl");
  auto cpu = make_renderer("cpu");
  geom::Scene scene = *geom::builtin_scene("torus");
  std::vector<geom::Vec3> ring;
  for (int i = 0; i <= 64; ++i) {
    const double a = 2 * core::kPi * i / 64;
    ring.push_back({1.0 * std::cos(a), 1.0 * std::sin(a), 0.5});
  }
  RenderSettings s = view({0.4, -2.6, 1.9});
  s.aovs = {Aov::Mask};
  s.analysis.kind = core::AnalysisKind::Curvature;
  s.curve_width_px = 3;
  const Frame cpu_plain = cpu->render(scene, s), gl_plain = gl->render(scene, s);
  scene.curves.push_back(ring);
  const Frame cpu_lines = cpu->render(scene, s), gl_lines = gl->render(scene, s);
  int changed_cpu = 0, changed_gl = 0, both = 0;
  for (std::size_t i = 0; i < cpu_plain.rgb.size(); i += 3) {
    const auto moved = [&](const Frame& a, const Frame& b) {
      return std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) +
                 std::abs(a.rgb[i + 2] - b.rgb[i + 2]) > 0.05f;
    };
    const bool c = moved(cpu_plain, cpu_lines), g = moved(gl_plain, gl_lines);
    changed_cpu += c, changed_gl += g, both += c && g;
  }
  EXPECT_GT(changed_cpu, 300);
  // The ribbons' edges are anti-aliased alike; a pixel's coverage may differ on the rim.
  EXPECT_GT(both, 0.9 * std::max(changed_cpu, changed_gl)) << changed_cpu << " cpu, " << changed_gl << " gl";
}

}  // namespace
}  // namespace cs::render
