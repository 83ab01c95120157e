// --exact-normals on the cpu backend: a coarse tessellation shaded with the exact normals
// looks like a fine tessellation; shaded with interpolated vertex normals it does not.
#include <cs/cad/cad_model.h>
#include <cs/core/presets.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <cs/geom/torus.h>

#include "cad/test_parts.h"
#include "support/temp_dir.h"

namespace cs::cad {
namespace {

geom::Scene torus_scene(const CadModel& m, double deflection, double angle_deg) {
  TessellationOptions o;
  o.deflection = deflection;
  o.angular_deflection = core::radians(angle_deg);
  Tessellation t = m.tessellate(o);
  geom::Scene s;
  s.meshes = std::move(t.meshes);
  s.exact_normals = t.exact_normals;
  return s;
}

render::RenderSettings settings() {
  render::RenderSettings s;
  s.width = 200;
  s.height = 150;
  s.camera.eye = {0, -9, 6};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.shading = *core::preset("default");
  s.aovs = {render::Aov::Mask};
  return s;
}

// Mean absolute difference of the colours over the pixels where both frames see the part.
double mean_difference(const render::Frame& a, const render::Frame& b) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (a.aov(x, y, 0) == 0 || b.aov(x, y, 0) == 0) continue;
      for (int c = 0; c < 3; ++c) sum += std::abs(a.rgb[3 * a.pixel(x, y) + c] - b.rgb[3 * b.pixel(x, y) + c]);
      ++n;
    }
  EXPECT_GT(n, 5000);
  return sum / (3.0 * n);
}

TEST(ExactNormals, CoarseMeshWithExactNormalsMatchesAFineMesh) {
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  auto cpu = render::make_renderer("cpu");
  render::RenderSettings s = settings();
  const geom::Scene fine = torus_scene(m, 0.0005, 3);
  const geom::Scene coarse = torus_scene(m, 0.05, 30);
  ASSERT_GT(fine.meshes[0].triangle_count(), 20 * coarse.meshes[0].triangle_count());
  const render::Frame reference = cpu->render(fine, s);
  const render::Frame interpolated = cpu->render(coarse, s);
  s.exact_normals = true;
  const render::Frame exact = cpu->render(coarse, s);
  const double d_interpolated = mean_difference(interpolated, reference);
  const double d_exact = mean_difference(exact, reference);
  std::printf("torus %zu vs %zu triangles: mean |difference| to the fine render: interpolated %.4f, exact %.4f\n",
              coarse.meshes[0].triangle_count(), fine.meshes[0].triangle_count(), d_interpolated, d_exact);
  EXPECT_GT(d_interpolated, 0.01);  // the coarse mesh shows
  EXPECT_LT(d_exact, 0.3 * d_interpolated);
}

TEST(ExactNormals, PerPixelNormalsAreTheAnalyticTorusNormals) {
  // The coarse CAD torus with exact normals against geom's analytic torus (sphere traced):
  // wherever both are hit, the normals agree to the Newton tolerance, though the mesh lies
  // up to 0.05 away from the surface.
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  render::RenderSettings s = settings();
  s.aovs = {render::Aov::Mask, render::Aov::NX, render::Aov::NY, render::Aov::NZ};
  s.exact_normals = true;
  auto cpu = render::make_renderer("cpu");
  const render::Frame exact = cpu->render(torus_scene(m, 0.05, 30), s);
  geom::Scene analytic;
  analytic.surfaces.push_back(std::make_shared<geom::Torus>(3.0, 1.0));
  s.exact_normals = false;
  const render::Frame truth = cpu->render(analytic, s);
  int n = 0, off = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (exact.aov(x, y, 0) == 0 || truth.aov(x, y, 0) == 0) continue;
      ++n;
      double err = 0;
      for (std::size_t c = 1; c <= 3; ++c) err = std::max(err, static_cast<double>(std::abs(exact.aov(x, y, c) - truth.aov(x, y, c))));
      if (err > 1e-5) ++off;
    }
  EXPECT_GT(n, 5000);
  // Where the coarse mesh and the true surface are hit in different places (near the
  // silhouette, or where the ray meets the mesh's other side first) the normals differ.
  EXPECT_LT(off, n / 50) << off << " of " << n << " pixels";
}

TEST(ExactNormals, FlatAndExactNormalsExcludeEachOther) {
  render::RenderSettings s = settings();
  s.exact_normals = true;
  s.flat_normals = true;
  EXPECT_NE(render::validate(s).find("exclude"), std::string::npos);
}

}  // namespace
}  // namespace cs::cad
