#pragma once
// The anti-aliasing checks of issue 3, shared by the CPU and GL tests: shimmer is the mean
// absolute difference of two frames whose camera moves sideways by half a pixel.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <cs/core/math.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/renderer.h>
#include <glm/geometric.hpp>

namespace cs::test {

// Over the pixels on the object in both frames (the outline moves with the camera whatever
// the filtering), when both frames carry the mask as their only AOV; else over all.
inline double mean_abs_difference(const render::Frame& a, const render::Frame& b) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t p = 0; p < a.rgb.size() / 3; ++p) {
    if (!a.aovs.empty() && (a.aov_data[p] == 0 || b.aov_data[p] == 0)) continue;
    for (int c = 0; c < 3; ++c) sum += std::abs(a.rgb[3 * p + c] - b.rgb[3 * p + c]);
    n += 3;
  }
  return sum / static_cast<double>(std::max<std::size_t>(n, 1));
}

// The heightfield seen from `distance` along the default view direction at 160x120.
inline render::RenderSettings heightfield_view(double distance) {
  const geom::Scene scene = *geom::builtin_scene("heightfield");
  render::RenderSettings s;
  s.width = 160, s.height = 120;
  s.aovs = {render::Aov::Mask};
  s.camera = scene.camera;
  s.camera.eye = s.camera.target + distance * glm::normalize(scene.camera.eye - scene.camera.target);
  return s;
}

inline double shimmer(render::Renderer& r, render::RenderSettings s) {
  const geom::Scene scene = *geom::builtin_scene("heightfield");
  const render::Frame a = r.render(scene, s);
  const geom::CameraFrame f = geom::camera_frame(s.camera);
  const double pixel = 2 * glm::length(s.camera.target - s.camera.eye) * std::tan(0.5 * s.camera.fov_y) / s.height;
  s.camera.eye += 0.5 * pixel * f.right;
  s.camera.target += 0.5 * pixel * f.right;
  return mean_abs_difference(a, r.render(scene, s));
}

}  // namespace cs::test

namespace cs::test {

// The distant view of the AA check: maxima every 2 degrees (prototype 0.25 degrees, the
// default's 8:1), the heightfield 12 units away: stripes far narrower than a pixel.
inline render::RenderSettings distant_heightfield() {
  render::RenderSettings s = heightfield_view(12);
  s.shading.cycle.g.spacing = core::radians(2);
  s.shading.cycle.g.profile = {core::ProfileKind::Gauss, core::radians(0.25)};
  return s;
}

// The close view: from above, 320x240, maxima every 30 degrees, so that they stay far
// apart on screen; the tests check that they are at least 8 pixels apart.
inline render::RenderSettings close_heightfield() {
  render::RenderSettings s = heightfield_view(4);
  s.width = 320, s.height = 240;
  s.camera.eye = {0, -1, 4};
  s.camera.up = {0, 1, 0};
  s.shading.cycle.g.spacing = core::radians(30);
  s.shading.cycle.g.profile = {core::ProfileKind::Gauss, core::radians(3.75)};
  return s;
}

// The closest the maxima come on screen, in pixels: spacing / max |grad alpha| from the
// alpha AOV (central differences between pixels on the object).
inline double closest_maxima_px(render::Renderer& r, render::RenderSettings s) {
  s.aa = false;
  s.aovs = {render::Aov::Alpha, render::Aov::Mask};
  const render::Frame f = r.render(*geom::builtin_scene("heightfield"), s);
  double worst = 0;
  for (int y = 1; y + 1 < f.height; ++y)
    for (int x = 1; x + 1 < f.width; ++x) {
      bool inside = true;
      for (int d = -1; d <= 1; ++d) inside = inside && f.aov(x + d, y, 1) > 0 && f.aov(x, y + d, 1) > 0;
      if (!inside) continue;
      const double gx = 0.5 * (f.aov(x + 1, y, 0) - f.aov(x - 1, y, 0));
      const double gy = 0.5 * (f.aov(x, y + 1, 0) - f.aov(x, y - 1, 0));
      worst = std::max(worst, std::hypot(gx, gy));
    }
  return s.shading.cycle.g.spacing / worst;
}

}  // namespace cs::test

namespace cs::test {

// The two checks of issue 3 on any backend: shimmer on the distant heightfield drops at
// least threefold with --aa on, and the close view is left as it is (within 1/255).
inline void check_antialiasing(render::Renderer& r) {
  render::RenderSettings s = distant_heightfield();
  s.aa = false;
  const double off = shimmer(r, s);
  s.aa = true;
  const double on = shimmer(r, s);
  std::printf("%s shimmer: aa off %.4f, aa on %.4f, ratio %.2f\n", r.backend().c_str(), off, on, off / on);
  EXPECT_GE(off / on, 3.0);

  render::RenderSettings c = close_heightfield();
  ASSERT_GE(closest_maxima_px(r, c), 8.0) << "the close view must keep maxima 8 pixels apart";
  c.aa = false;
  const render::Frame unfiltered = r.render(*geom::builtin_scene("heightfield"), c);
  c.aa = true;
  EXPECT_LE(mean_abs_difference(unfiltered, r.render(*geom::builtin_scene("heightfield"), c)), 1.0 / 255);
}

}  // namespace cs::test
