// Lock patterns (RenderSettings::pattern_camera): the stripes stay on the object while the
// view turns, as Alias' "lock texture" and Rhino's static zebra do.
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace cs::render {
namespace {

using core::Vec3;

constexpr int kAlpha = 0, kMask = 1, kDepth = 2;  // the AOVs asked for below

RenderSettings sphere_settings(const geom::Camera& camera) {
  RenderSettings s;
  s.width = 200, s.height = 150;
  s.camera = camera;
  s.shading = *core::preset("default");
  s.aovs = {Aov::Alpha, Aov::Mask, Aov::Depth};
  s.aa = false;
  return s;
}

// The camera turned by `degrees` about the up axis through its target.
geom::Camera turned(geom::Camera c, double degrees) {
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), degrees * M_PI / 180, c.up);
  c.eye = c.target + Vec3(r * glm::dvec4(c.eye - c.target, 0.0));
  return c;
}

// Mean |alpha(a) - alpha(b)| over the points of the surface seen in `a` that `b` shows too.
double mean_alpha_change(const Frame& a, const RenderSettings& sa, const Frame& b, const RenderSettings& sb, int& points) {
  const geom::CameraFrame fa = geom::camera_frame(sa.camera), fb = geom::camera_frame(sb.camera);
  double sum = 0;
  points = 0;
  for (int y = 0; y < a.height; y += 3)
    for (int x = 0; x < a.width; x += 3) {
      if (a.aov(x, y, kMask) < 1) continue;
      const geom::Ray ray = geom::primary_ray(sa.camera, fa, sa.width, sa.height, x + 0.5, y + 0.5);
      const Vec3 point = ray.origin + ray.direction * (a.aov(x, y, kDepth) / glm::dot(ray.direction, -fa.back));
      const auto p = geom::project_to_image(sb.camera, fb, sb.width, sb.height, point);
      if (!p) continue;
      const int bx = static_cast<int>(p->x), by = static_cast<int>(p->y);
      if (bx < 1 || by < 1 || bx >= b.width - 1 || by >= b.height - 1 || b.aov(bx, by, kMask) < 1) continue;
      if (std::abs(b.aov(bx, by, kDepth) - p->depth) > 0.02) continue;  // hidden in b
      sum += std::abs(a.aov(x, y, kAlpha) - b.aov(bx, by, kAlpha));
      ++points;
    }
  return sum / std::max(points, 1);
}

TEST(LockedPatterns, StayOnTheObjectWhileTheViewTurns) {
  const geom::Scene scene = *geom::builtin_scene("sphere");
  const auto cpu = make_renderer("cpu");
  RenderSettings before = sphere_settings(scene.camera);
  const Frame a = cpu->render(scene, before);
  RenderSettings locked = sphere_settings(turned(scene.camera, 25));
  const RenderSettings free = locked;
  locked.pattern_camera = scene.camera;
  int n_locked = 0, n_free = 0;
  const double stuck = mean_alpha_change(a, before, cpu->render(scene, locked), locked, n_locked);
  const double moved = mean_alpha_change(a, before, cpu->render(scene, free), free, n_free);
  EXPECT_GT(n_locked, 1000);
  EXPECT_EQ(n_locked, n_free);
  // Unlocked, the reflection turns with the view: alpha moves by tenths of a radian. Locked,
  // it stays up to where a point falls between the second image's pixel centres (alpha's
  // slope is up to ~0.03 rad a pixel here).
  EXPECT_GT(moved, 0.2) << "the free view's stripes must move";
  EXPECT_LT(stuck, 0.02) << "locked stripes moved by " << stuck << " rad";
}

TEST(LockedPatterns, LockedToTheCameraItselfChangesNothing) {
  const geom::Scene scene = *geom::builtin_scene("torus");
  const auto cpu = make_renderer("cpu");
  RenderSettings s = sphere_settings(scene.camera);
  s.shading.silhouette.enabled = true;  // drawn by the renderer while locked: the same place
  const Frame free = cpu->render(scene, s);
  s.pattern_camera = s.camera;
  const Frame locked = cpu->render(scene, s);
  double worst = 0;
  for (std::size_t i = 0; i < free.rgb.size(); ++i) worst = std::max(worst, double(std::abs(free.rgb[i] - locked.rgb[i])));
  EXPECT_LT(worst, 1e-4);  // V towards the eye instead of -dir: equal up to rounding
}

TEST(LockedPatterns, SilhouettesFollowTheCameraNotTheLock) {
  // Locked to a view from the far side, the silhouettes must still outline the sphere as
  // the camera sees it, and nowhere inside it.
  const geom::Scene scene = *geom::builtin_scene("sphere");
  RenderSettings s = sphere_settings(scene.camera);
  s.shading.silhouette.enabled = true;
  s.shading.silhouette.colour = core::Rgb{1, 0, 1};
  s.pattern_camera = turned(scene.camera, 90);
  const Frame f = make_renderer("cpu")->render(scene, s);
  const geom::CameraFrame cf = geom::camera_frame(s.camera);
  int outline = 0, inside = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      if (f.aov(x, y, kMask) < 1) continue;
      const std::size_t p = f.pixel(x, y);
      const bool magenta = f.rgb[3 * p] == 1 && f.rgb[3 * p + 1] == 0 && f.rgb[3 * p + 2] == 1;
      const geom::Ray ray = geom::primary_ray(s.camera, cf, s.width, s.height, x + 0.5, y + 0.5);
      const Vec3 point = ray.origin + ray.direction * (f.aov(x, y, kDepth) / glm::dot(ray.direction, -cf.back));
      const double n_dot_v = glm::dot(glm::normalize(point), -ray.direction);  // the unit sphere's normal
      if (n_dot_v < s.shading.silhouette.threshold - 0.02) outline += magenta;
      if (n_dot_v > s.shading.silhouette.threshold + 0.02) inside += magenta;
    }
  EXPECT_GT(outline, 100);
  EXPECT_EQ(inside, 0);
}

}  // namespace
}  // namespace cs::render
