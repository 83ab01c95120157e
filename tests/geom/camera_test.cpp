#include <cs/geom/camera.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {
namespace {

TEST(Camera, CentrePixelLooksAtTarget) {
  Camera c;
  c.eye = {1, 2, 5};
  c.target = {0, 0, 0};
  const Ray r = primary_ray(c, camera_frame(c), 100, 80, 50, 40);
  EXPECT_NEAR(glm::length(r.direction - glm::normalize(c.target - c.eye)), 0, 1e-12);
}

TEST(Camera, PerspectiveTopEdgeIsHalfTheFieldOfViewUp) {
  Camera c;
  c.fov_y = core::radians(60);
  const CameraFrame f = camera_frame(c);
  const Ray top = primary_ray(c, f, 200, 100, 100, 0);  // top edge, middle column
  EXPECT_NEAR(std::acos(glm::dot(top.direction, -f.back)), core::radians(30), 1e-12);
  EXPECT_GT(glm::dot(top.direction, f.up), 0);
  const Ray left = primary_ray(c, f, 200, 100, 0, 50);
  EXPECT_LT(glm::dot(left.direction, f.right), 0);  // i from the left
}

TEST(Camera, OrthographicRaysAreParallelAndSpanTheViewHeight) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.view_height = 3;
  const CameraFrame f = camera_frame(c);
  const Ray top = primary_ray(c, f, 100, 100, 50, 0), bottom = primary_ray(c, f, 100, 100, 50, 100);
  EXPECT_NEAR(glm::length(top.direction - bottom.direction), 0, 1e-15);
  EXPECT_NEAR(glm::length(top.origin - bottom.origin), 3, 1e-12);
  EXPECT_GT(glm::dot(top.origin - bottom.origin, f.up), 0);  // j from the top
}

TEST(Camera, FrameIsRightHandedWithZTowardsViewer) {
  Camera c;
  c.eye = {3, 1, 2};
  c.up = {0, 0, 1};
  const CameraFrame f = camera_frame(c);
  EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), f.back), 1, 1e-12);
  EXPECT_GT(glm::dot(f.back, c.eye - c.target), 0);
  EXPECT_NEAR(glm::length(f.to_world({0, 0, 1}) - f.back), 0, 1e-15);
  // to_camera undoes to_world (the viewer keeps a world-fixed light in camera terms).
  const Vec3 d{0.3, -0.8, 0.5};
  EXPECT_NEAR(glm::length(f.to_camera(f.to_world(d)) - d), 0, 1e-15);
  EXPECT_NEAR(glm::length(f.to_camera(f.right) - Vec3{1, 0, 0}), 0, 1e-15);
}

TEST(Camera, ValidateNamesTheProblem) {
  Camera c;
  c.up = {0, 0, 0};
  EXPECT_NE(validate(c).find("up vector is zero"), std::string::npos);
  c.up = {0, 0, 1};  // parallel to the view direction from (0,0,4)
  EXPECT_NE(validate(c).find("parallel"), std::string::npos);
  c = Camera{};
  c.target = c.eye;
  EXPECT_NE(validate(c).find("coincide"), std::string::npos);
  c = Camera{};
  c.fov_y = 0;
  EXPECT_NE(validate(c).find("field of view"), std::string::npos);
  EXPECT_EQ(validate(Camera{}), "");
}

}  // namespace
}  // namespace cs::geom
