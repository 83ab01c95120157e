// A drag turns the view by the distance dragged: the gesture keeps no per-frame state, so
// the same cursor path seen in 1, 7 or 200 frames (positions repeated, as frames without
// motion give) ends at the same camera, N pixels turn by N * pi / height, and a pitch held
// at its limit comes back. (The viewer's use of it, with real events, is tested under Xvfb
// in viewer_xvfb_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "cs/view/drag_gesture.h"
#include "cs/view/view_layout.h"

namespace cs::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

OrbitCamera start_camera() {
  OrbitCamera c;
  c.up = {0, 0, 1};
  c.target = {1, 2, 3};
  c.distance = 7;
  c.yaw = 0.3, c.pitch = 0.2;
  return c;
}

// The camera after the cursor goes from (100, 100) by (dx, dy) in `frames` equal steps,
// each frame looking at the cursor once.
OrbitCamera drag_in_frames(DragGesture::Kind kind, double dx, double dy, int frames, int height) {
  DragGesture d;
  d.begin(kind, 100, 100, start_camera(), {0, 0, 1});
  OrbitCamera c = start_camera();
  for (int f = 1; f <= frames; ++f) {
    const double t = static_cast<double>(f) / frames;
    c = d.camera_at(100 + t * dx, 100 + t * dy, height);
    c = d.camera_at(100 + t * dx, 100 + t * dy, height);  // a frame without motion changes nothing
  }
  d.end();
  EXPECT_FALSE(d.active());
  return c;
}

TEST(DragGesture, TurnsByTheDistanceDraggedAtAnyFrameRate) {
  const int height = 600;
  const OrbitCamera one = drag_in_frames(DragGesture::Kind::Orbit, 10, 0, 1, height);
  // 10 pixels: 10 * pi / 600 of yaw (3 degrees), to the left for a drag to the right.
  EXPECT_NEAR(one.yaw, 0.3 - 10 * kPi / height, 1e-12);
  EXPECT_NEAR(one.pitch, 0.2, 1e-12);
  for (int frames : {2, 7, 200}) {
    const OrbitCamera many = drag_in_frames(DragGesture::Kind::Orbit, 10, 0, frames, height);
    EXPECT_NEAR(many.yaw, one.yaw, 1e-12) << frames << " frames";
    EXPECT_NEAR(glm::length(many.camera().eye - one.camera().eye), 0, 1e-12) << frames << " frames";
  }
}

TEST(DragGesture, APitchHeldAtItsLimitComesBack) {
  // Up far past the pole and back to the start: the camera is where it began, as the
  // cursor is (a per-frame sum would have lost the part clamped at the limit).
  DragGesture d;
  d.begin(DragGesture::Kind::Orbit, 50, 50, start_camera(), {0, 0, 1});
  (void)d.camera_at(50, 50 + 2000, 600);
  const OrbitCamera back = d.camera_at(50, 50, 600);
  EXPECT_NEAR(back.pitch, 0.2, 1e-12);
  EXPECT_NEAR(back.yaw, 0.3, 1e-12);
}

TEST(DragGesture, PansAndMovesTheLightByTheDistanceToo) {
  const OrbitCamera pan1 = drag_in_frames(DragGesture::Kind::Pan, 30, -20, 1, 400);
  const OrbitCamera pan9 = drag_in_frames(DragGesture::Kind::Pan, 30, -20, 9, 400);
  EXPECT_NEAR(glm::length(pan1.target - pan9.target), 0, 1e-12);
  EXPECT_GT(glm::length(pan1.target - start_camera().target), 0.1);  // it moved
  EXPECT_NEAR(pan1.yaw, 0.3, 1e-12);

  DragGesture d;
  d.begin(DragGesture::Kind::Light, 0, 0, start_camera(), {0, 0, 1});
  const core::Vec3 a = d.light_at(100, 0, 200);  // half a window height: a quarter turn
  EXPECT_NEAR(a.x, 1, 1e-12);
  EXPECT_NEAR(glm::length(d.camera_at(100, 0, 200).camera().eye - start_camera().camera().eye), 0, 1e-12);
}

TEST(ViewLayout, TheViewLiesRightOfThePanelsOrFillsTheWindow) {
  const ViewRect v = view_area(800, 600, true, 340);
  EXPECT_EQ(v.x, 340);
  EXPECT_EQ(v.width, 460);
  EXPECT_EQ(v.height, 600);
  const ViewRect hidden = view_area(800, 600, false, 340);
  EXPECT_EQ(hidden.x, 0);
  EXPECT_EQ(hidden.width, 800);
  // A small window keeps at least 55% of its width for the view.
  EXPECT_EQ(view_area(400, 300, true, 340).x, 180);
  // Window points map to the frame's pixels, at any frame resolution; the panel maps to none.
  int fx = 0, fy = 0;
  EXPECT_FALSE(frame_pixel(v, 460, 600, 339.5, 10, fx, fy));
  ASSERT_TRUE(frame_pixel(v, 460, 600, 340, 0, fx, fy));
  EXPECT_EQ(fx, 0);
  ASSERT_TRUE(frame_pixel(v, 230, 300, 799.9, 599.9, fx, fy));  // half resolution while moving
  EXPECT_EQ(fx, 229);
  EXPECT_EQ(fy, 299);
}

}  // namespace
}  // namespace cs::view
