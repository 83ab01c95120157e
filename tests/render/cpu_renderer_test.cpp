#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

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
  // of the spacing, whatever the view. Each peak pixel (s_c a local maximum across the
  // stripe) is checked against the angle of the analytic normal at its centre: a maximum
  // symmetric in the angle, sampled at pixel centres, lies nearer the peak pixel than its
  // neighbours along the direction searched, so the angle at the peak pixel is within half
  // a pixel's step (in closed form, to either neighbour) of a multiple of the spacing.
  RenderSettings s = ortho_sphere_settings(160);
  s.light.direction = {1, 0.5, 0.6};
  core::apply_mode(s.shading, core::Mode::Isophotes);
  const double spacing = s.shading.cycle.g.spacing;
  const Frame f = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  const test::V3 l = test::ref_unit({1, 0.5, 0.6});
  // The angle of N.L at image point (px, py) in pixels, N the unit sphere's normal there.
  const auto angle = [&](double px, double py) {
    const double u = (px / f.width - 0.5) * 2.5, v = (0.5 - py / f.height) * 2.5;
    const double nz = std::sqrt(std::max(0.0, 1 - u * u - v * v));
    return std::acos(std::clamp(test::ref_dot({u, v, nz}, l), -1.0, 1.0));
  };
  int peaks = 0;
  for (int y = 2; y + 2 < f.height; ++y)
    for (int x = 2; x + 2 < f.width; ++x) {
      bool inside = true;
      for (int d = -2; d <= 2; ++d) inside = inside && f.aov(x + d, y, 5) > 0 && f.aov(x, y + d, 5) > 0;
      const float c = f.aov(x, y, 0);
      if (!inside || c < 0.9f) continue;
      const double cx = x + 0.5, cy = y + 0.5;
      // Across the stripe: the axis along which the analytic angle changes fastest.
      const double gx = angle(cx + 0.5, cy) - angle(cx - 0.5, cy), gy = angle(cx, cy + 0.5) - angle(cx, cy - 0.5);
      const int sx = std::abs(gx) >= std::abs(gy) ? 1 : 0, sy = 1 - sx;
      if (c < f.aov(x + sx, y + sy, 0) || c < f.aov(x - sx, y - sy, 0)) continue;
      const double a = angle(cx, cy);
      // s_c(x) >= s_c(x +- 1) puts the peak nearer x than x +- 1: |a - k spacing| is at most
      // half the step to the neighbour on the side the peak lies (the larger, to be safe).
      const double step = 0.5 * std::max(std::abs(angle(cx + sx, cy + sy) - a), std::abs(angle(cx - sx, cy - sy) - a));
      if (a < 4 * step) continue;  // at the light's own point the stripes close up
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

TEST(CpuRenderer, FlatNormalsAreTheFacetNormals) {
  // Each pixel's normal AOV is the unit normal of the triangle its centre's ray hits first,
  // the triangles intersected here in double from the mesh's own (float) corners.
  RenderSettings s = ortho_sphere_settings(64);
  geom::Scene scene;
  scene.meshes.push_back(geom::tessellate_sphere(Vec3{0}, 1.0, 8, 16));
  s.flat_normals = true;
  const Frame flat = make_renderer("cpu")->render(scene, s);
  const geom::TriangleMesh& m = scene.meshes[0];
  int checked = 0;
  std::vector<test::V3> seen;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const double u = ((x + 0.5) / s.width - 0.5) * 2.5, v = (0.5 - (y + 0.5) / s.height) * 2.5;
      // The ray (u, v, 5) - t z against every triangle: the nearest hit, and how near its
      // edges it falls (the smallest barycentric coordinate).
      double best_t = INFINITY, edge = 0;
      test::V3 best_n{0, 0, 0};
      for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const auto corner = [&](int k) {
          const glm::vec3& q = m.positions[m.indices[i + k]];
          return test::V3{q.x, q.y, q.z};
        };
        const test::V3 a = corner(0), b = corner(1), c = corner(2);
        const test::V3 n = test::ref_cross(test::ref_sub(b, a), test::ref_sub(c, a));
        if (std::abs(n.z) < 1e-12) continue;  // seen edge-on
        const double z = a.z - (n.x * (u - a.x) + n.y * (v - a.y)) / n.z;
        const test::V3 p{u, v, z};
        const double area = test::ref_dot(n, n);
        const double wb = test::ref_dot(test::ref_cross(test::ref_sub(p, a), test::ref_sub(c, a)), n) / area;
        const double wc = test::ref_dot(test::ref_cross(test::ref_sub(b, a), test::ref_sub(p, a)), n) / area;
        const double w = std::min({1 - wb - wc, wb, wc});
        if (w < -1e-9 || 5 - z >= best_t) continue;
        best_t = 5 - z, edge = w, best_n = test::ref_unit(n.z < 0 ? test::ref_scale(-1, n) : n);
      }
      const bool hit = std::isfinite(best_t);
      if (hit && edge < 1e-4) continue;  // on an edge: either facet may take it
      ASSERT_EQ(flat.aov(x, y, 5), hit ? 1.0f : 0.0f) << x << "," << y;
      if (!hit) continue;
      // Embree's geometric normal in float, normalised and stored in float: ~1e-7.
      EXPECT_NEAR(flat.aov(x, y, 2), best_n.x, 1e-6) << x << "," << y;
      EXPECT_NEAR(flat.aov(x, y, 3), best_n.y, 1e-6) << x << "," << y;
      EXPECT_NEAR(flat.aov(x, y, 4), best_n.z, 1e-6) << x << "," << y;
      ++checked;
      if (std::none_of(seen.begin(), seen.end(), [&](const test::V3& q) { return test::ref_dot(q, best_n) > 1 - 1e-9; }))
        seen.push_back(best_n);
    }
  EXPECT_GT(checked, 1500);  // the disc covers half of the 4096 pixels
  EXPECT_GT(seen.size(), 60u);  // the 8 x 16 UV sphere shows some 64 facets' normals (quads are planar)
}

TEST(CpuRenderer, SupersamplingAveragesAndKeepsCentreSampleAovs) {
  RenderSettings s = ortho_sphere_settings(32);
  // One colour all over the sphere (ambient only), so that a rim pixel is
  // c K + (1 - c) background with c the share of the pixel the disc covers.
  s.shading.pattern = core::Pattern::None;
  s.shading.phong.kd = 0;
  const Frame one = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  s.spp = 64;
  const Frame many = make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  EXPECT_EQ(one.aov_data, many.aov_data);  // AOVs come from the centre sample
  const test::C3 k = test::ref_scale(s.shading.phong.ka, test::ref_rgb(s.shading.phong.colour));
  const test::C3 bg = test::ref_rgb(s.background);
  // How well 64 samples of the R2 sequence (the centre, then fractional parts of
  // 0.5 + i / g, 0.5 + i / g^2, g the plastic number: docs/cli.md) estimate the share of a
  // pixel on one side of a straight edge: the worst over edges of all directions and
  // offsets, found here by brute force. The rim bends across a pixel by its sagitta,
  // pixel^2 / (8 R) = pixel / 102 for R = 1, which moves the true share by under 1/102.
  constexpr double g = 1.32471795724474602596;
  std::vector<std::pair<double, double>> r2{{0.5, 0.5}};
  for (int i = 1; i < s.spp; ++i) {
    const double px = 0.5 + i / g, py = 0.5 + i / (g * g);
    r2.emplace_back(px - std::floor(px), py - std::floor(py));
  }
  double discrepancy = 0;
  for (int a = 0; a < 180; ++a) {  // (the other half: the complements, the same errors)
    const double cx = std::cos(core::radians(a + 0.5)), cy = std::sin(core::radians(a + 0.5));
    for (int o = -150; o <= 150; ++o) {
      const double offset = o / 200.0;  // the edge: (x - 0.5) cx + (y - 0.5) cy = offset
      int in = 0, fine = 0;
      for (const auto& [px, py] : r2) in += (px - 0.5) * cx + (py - 0.5) * cy < offset;
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) fine += ((i + 0.5) / 64 - 0.5) * cx + ((j + 0.5) / 64 - 0.5) * cy < offset;
      discrepancy = std::max(discrepancy, std::abs(in / static_cast<double>(s.spp) - fine / 4096.0));
    }
  }
  // Add the search's own coarseness: the offsets' grid of 1/200 misses the worst edge by
  // at most a sqrt(2) / 200 strip of area, and the 64 x 64 share errs by at most the
  // cells the edge cuts, 2 / 64 of them, by up to one cell each.
  const double bound = discrepancy + 1.0 / 102 + 1.5 / 200 + 2.0 / 64;
  int rim = 0;
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      // The share of the pixel inside the unit disc, from 128 x 128 sub-samples.
      int in = 0;
      for (int j = 0; j < 128; ++j)
        for (int i = 0; i < 128; ++i) {
          const double u = ((x + (i + 0.5) / 128) / s.width - 0.5) * 2.5, v = (0.5 - (y + (j + 0.5) / 128) / s.height) * 2.5;
          in += u * u + v * v < 1;
        }
      const double c = in / (128.0 * 128.0);
      if (c < 0.05 || c > 0.95) continue;
      ++rim;
      const test::C3 want = test::ref_add(test::ref_scale(c, k), test::ref_scale(1 - c, bg));
      const std::size_t p = many.pixel(x, y) * 3;
      const double d = std::max({std::abs(many.rgb[p] - want.r), std::abs(many.rgb[p + 1] - want.g),
                                 std::abs(many.rgb[p + 2] - want.b)});
      worst = std::max(worst, d / std::max({std::abs(k.r - bg.r), std::abs(k.g - bg.g), std::abs(k.b - bg.b)}));
      EXPECT_NEAR(many.rgb[p], want.r, bound * std::abs(k.r - bg.r) + 1e-6) << x << "," << y << " c " << c;
      EXPECT_NEAR(many.rgb[p + 1], want.g, bound * std::abs(k.g - bg.g) + 1e-6) << x << "," << y << " c " << c;
      EXPECT_NEAR(many.rgb[p + 2], want.b, bound * std::abs(k.b - bg.b) + 1e-6) << x << "," << y << " c " << c;
    }
  std::printf("rim pixels %d, worst coverage error %.4f, bound %.4f (R2 discrepancy %.4f)\n", rim, worst, bound,
              discrepancy);
  EXPECT_GT(rim, 40);  // the rim crosses some 2 pi 12.8 = 80 pixels
}

// Anti-aliased images one pixel wide or high (and odd in both): every pixel's quad partner
// lies off the image or outside its band of rows, and is found by another ray; each pixel
// is the one of a wider image's column or row through the same centre.
TEST(CpuRenderer, AntialiasedImagesOnePixelWideOrHighMatchAWiderOne) {
  const geom::Scene scene = *geom::builtin_scene("sphere");
  RenderSettings wide = ortho_sphere_settings(33);
  wide.aa = true;
  wide.aovs.clear();
  wide.shading = *core::preset("default");
  const auto render = [&](int w, int h) {
    RenderSettings s = wide;
    s.width = w, s.height = h;
    s.camera.view_height = wide.camera.view_height * h / 33.0;  // the same pixel size
    return make_renderer("cpu")->render(scene, s);
  };
  const Frame full = render(33, 33), column = render(1, 33), row = render(33, 1);
  int lit = 0;
  for (int y = 0; y < 33; ++y) {
    // The column is the full image's middle column; its levels come from rays one pixel off
    // it, as the full image's from its neighbours: the same pixel values up to the levels'
    // own choice of side (compared loosely, as a colour).
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(column.rgb[3 * y + c], full.rgb[full.pixel(16, y) * 3 + c], 0.1) << y;
    lit += column.rgb[3 * y + 1] > 0.2f;
  }
  for (int x = 0; x < 33; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(row.rgb[3 * x + c], full.rgb[full.pixel(x, 16) * 3 + c], 0.1) << x;
  EXPECT_GT(lit, 10);  // the sphere is in the column
}

TEST(CpuRenderer, ReportsProgressUpToCompletion) {
  RenderSettings s = ortho_sphere_settings(40);
  std::mutex m;
  std::vector<double> values;
  s.progress = [&](double f) {
    const std::lock_guard<std::mutex> lock(m);
    values.push_back(f);
  };
  (void)make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  // Rows finish in any order on many threads: each row's fraction k / height exactly once.
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted.size(), static_cast<std::size_t>(s.height));
  for (int k = 0; k < s.height; ++k) EXPECT_DOUBLE_EQ(sorted[k], (k + 1.0) / s.height);
  // On one thread the calls come in order: never decreasing, ending at 1.
  values.clear();
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    (void)make_renderer("cpu")->render(*geom::builtin_scene("sphere"), s);
  }
  ASSERT_FALSE(values.empty());
  for (std::size_t i = 1; i < values.size(); ++i) EXPECT_GE(values[i], values[i - 1]) << i;
  EXPECT_DOUBLE_EQ(values.back(), 1.0);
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
