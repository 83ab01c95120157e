#pragma once
// Pinhole (perspective) and orthographic cameras. Pixel (i, j), i from the left and j
// from the top, covers [i, i+1) x [j, j+1); its centre is (i + 0.5, j + 0.5).
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "cs/geom/ray.h"

namespace cs::geom {

enum class Projection { Perspective, Orthographic };

struct Camera {
  Projection projection = Projection::Perspective;
  Vec3 eye{0, 0, 4};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_y = core::radians(40);  // perspective: vertical field of view, radians
  double view_height = 2.5;          // orthographic: height of the view in world units
};

// The camera's orthonormal frame: x right, y up, z towards the viewer (backwards).
struct CameraFrame {
  Vec3 right, up, back;
  // A camera-space direction (x right, y up, z towards the viewer) in world space.
  [[nodiscard]] Vec3 to_world(const Vec3& camera_space) const {
    return camera_space.x * right + camera_space.y * up + camera_space.z * back;
  }
  // A world-space direction in camera space (the inverse of to_world).
  [[nodiscard]] Vec3 to_camera(const Vec3& world) const {
    return {glm::dot(world, right), glm::dot(world, up), glm::dot(world, back)};
  }
};

// Empty if the camera is usable, else one line naming the problem.
[[nodiscard]] std::string validate(const Camera& camera);
[[nodiscard]] CameraFrame camera_frame(const Camera& camera);

// The ray through image point (x, y) in pixel units (x from the left, y from the top) of a
// width x height image.
[[nodiscard]] Ray primary_ray(const Camera& camera, const CameraFrame& frame, int width,
                              int height, double x, double y);

// primary_ray for the many pixels of one view: its aspect and tan(fov / 2) taken once
// (primary_ray is this, made for one ray).
class PrimaryRays {
 public:
  PrimaryRays(const Camera& camera, const CameraFrame& frame, int width, int height);
  [[nodiscard]] Ray operator()(double x, double y) const;

 private:
  Camera camera_;
  CameraFrame frame_;
  double width_, height_, aspect_, scale_;  // scale_: half the view height, or tan(fov / 2)
};

// Where a world point appears: image x, y in pixel units (as primary_ray takes them) and
// its depth along the view direction. nullopt behind a perspective camera's eye.
struct ImagePoint {
  double x, y, depth;
};
[[nodiscard]] std::optional<ImagePoint> project_to_image(const Camera& camera, const CameraFrame& frame,
                                                         int width, int height, const Vec3& point);

}  // namespace cs::geom
