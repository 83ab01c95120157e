// Volumes on the cpu backend: the isosurface of the sphere's distance field, rendered with
// its gradient as normal, against the exact analytic sphere at the same camera: the normal
// AOVs agree with the analytic normal, and s_c with core's value for it.
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/sphere.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cs::render
