// The viewer's camera: a camera read into the orbit comes back the same; a drag of one
// window height turns half a turn; a pan moves the target across the view by the drag's
// world size; the wheel zooms by 10% a step; F frames the bounds; the standard views look
// from where CAD users expect (front from -y for z up, from +z for y up).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "cs/view/orbit_camera.h"

namespace cs::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_near(const core::Vec3& a, const core::Vec3& b, double tolerance) {
  EXPECT_LT(glm::length(a - b), tolerance) << a.x << "," << a.y << "," << a.z << " vs " << b.x << "," << b.y << "," << b.z;
}

TEST(OrbitCamera, ReadsACameraBackUnchanged) {
  geom::Camera c;
  c.eye = {3, -4, 2};
  c.target = {0.5, 0.25, -1};
  c.up = {0, 0, 1};
  c.fov_y = 0.6;
  const geom::Camera back = OrbitCamera::from(c).camera();
  expect_near(back.eye, c.eye, 1e-9);
  expect_near(back.target, c.target, 1e-12);
  EXPECT_EQ(back.fov_y, c.fov_y);
  c.up = {0, 1, 0};
  c.eye = {1, 2, 5};
  expect_near(OrbitCamera::from(c).camera().eye, c.eye, 1e-9);
}

TEST(OrbitCamera, DragsTurnPansAndZooms) {
  geom::Camera c;
  c.eye = {0, -5, 0};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  OrbitCamera o = OrbitCamera::from(c);
  o.orbit(600, 0, 600);  // one window height sideways: half a turn about z
  expect_near(o.camera().eye, {0, 5, 0}, 1e-9);
  o.orbit(0, 150, 600);  // a quarter height down: the eye rises 45 degrees
  expect_near(o.camera().eye, {0, 5 * std::cos(kPi / 4), 5 * std::sin(kPi / 4)}, 1e-9);
  o.orbit(0, 10000, 600);  // never over the pole
  EXPECT_LT(o.camera().eye.z, 5.0);
  EXPECT_GT(o.camera().eye.z, 4.99);

  OrbitCamera p = OrbitCamera::from(c);
  const geom::CameraFrame f = geom::camera_frame(p.camera());
  // 100 px of a 500 px high view: 1/5 of the view's height at the target's distance.
  const double height = 2 * 5 * std::tan(0.5 * p.fov_y);
  p.pan(100, 0, 500);
  expect_near(p.target, -0.2 * height * f.right, 1e-9);
  expect_near(p.camera().eye - p.target, c.eye - c.target, 1e-9);  // the view direction stays

  OrbitCamera z = OrbitCamera::from(c);
  z.zoom(2);
  EXPECT_NEAR(z.distance, 5 * 0.81, 1e-12);
  z.zoom(-2);
  EXPECT_NEAR(z.distance, 5, 1e-12);
}

TEST(OrbitCamera, LooksFromTheStandardViews) {
  OrbitCamera o;
  o.up = {0, 0, 1};
  o.fov_y = 0.7;
  o.target = {2, 3, 1.5};
  o.distance = 6;
  const auto direction = [&] { return glm::normalize(o.camera().eye - o.target); };
  o.look_from(StandardView::Front);
  expect_near(direction(), {0, -1, 0}, 1e-6);
  o.look_from(StandardView::Side);
  expect_near(direction(), {1, 0, 0}, 1e-6);
  o.look_from(StandardView::Top);
  EXPECT_GT(direction().z, std::cos(core::radians(1.01)));  // within the pole's one degree
  EXPECT_LT(direction().y, 0);  // leaning to the front, as --view top has the model's back up on screen
  o.look_from(StandardView::Iso);
  expect_near(direction(), glm::normalize(core::Vec3{1, -1, 1}), 1e-6);
  o.up = {0, 1, 0};
  o.look_from(StandardView::Front);
  expect_near(direction(), {0, 0, 1}, 1e-6);
}

}  // namespace
}  // namespace cs::view
