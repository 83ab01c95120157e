// The first view framed by what is drawn (geom::fitted_camera): the points' projection,
// computed here from the camera's own frame, is centred in the image and reaches `fill` of
// its half-width or half-height exactly, with the view's direction and up unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "cs/geom/view_fit.h"

namespace cs::geom {
namespace {

// A long bar off the origin: [2, 12] x [0, 1] x [0, 3], its corners as a mesh's vertices.
Scene bar() {
  Scene s;
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? 12 : 2, i & 2 ? 1 : 0, i & 4 ? 3 : 0);
  m.indices = {0, 1, 2};
  s.meshes.push_back(std::move(m));
  return s;
}

struct ImageExtent {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
};

// The points' image coordinates in units of the half-width and half-height.
ImageExtent project(const Camera& c, const Scene& s, double aspect) {
  const Vec3 f = glm::normalize(c.target - c.eye), r = glm::normalize(glm::cross(f, c.up)), u = glm::cross(r, f);
  const double ty = std::tan(0.5 * c.fov_y), tx = aspect * ty;
  ImageExtent p;
  for (const glm::vec3& q32 : s.meshes[0].positions) {
    const Vec3 q = Vec3(q32) - c.eye;
    double x = glm::dot(q, r), y = glm::dot(q, u);
    if (c.projection == Projection::Orthographic) {
      x /= 0.5 * c.view_height * aspect, y /= 0.5 * c.view_height;
    } else {
      x /= glm::dot(q, f) * tx, y /= glm::dot(q, f) * ty;
    }
    p.x_lo = std::min(p.x_lo, x), p.x_hi = std::max(p.x_hi, x);
    p.y_lo = std::min(p.y_lo, y), p.y_hi = std::max(p.y_hi, y);
  }
  return p;
}

Camera looking_down() {
  Camera c;
  c.target = {0, 0, 0};
  c.eye = {6, -9, 7};  // as a model's first view looks down on it
  c.up = {0, 0, 1};
  c.fov_y = 0.7;
  return c;
}

TEST(FittedCamera, CentresThePointsAndFillsTheNarrowerExtent) {
  const Scene s = bar();
  for (double aspect : {4.0 / 3.0, 0.6}) {
    const Camera c = fitted_camera(looking_down(), s, aspect, 0.9);
    const ImageExtent p = project(c, s, aspect);
    // The first side to reach 0.9 reaches it exactly (the distance is solved for it).
    EXPECT_NEAR(std::max({-p.x_lo, p.x_hi, -p.y_lo, p.y_hi}), 0.9, 1e-9) << aspect;
    EXPECT_LE(std::max({-p.x_lo, p.x_hi, -p.y_lo, p.y_hi}), 0.9 + 1e-9);
    // Centred: to 0.1% of the extent, where the rounds of centre and distance stop.
    EXPECT_NEAR(p.x_lo + p.x_hi, 0, 0.004) << aspect;
    EXPECT_NEAR(p.y_lo + p.y_hi, 0, 0.004) << aspect;
    // The direction of view and up kept.
    const Camera o = looking_down();
    EXPECT_NEAR(glm::length(glm::normalize(c.target - c.eye) - glm::normalize(o.target - o.eye)), 0, 1e-12);
    EXPECT_EQ(c.up, o.up);
  }
}

TEST(FittedCamera, OrthographicGetsTheHeightThatHoldsThePoints) {
  const Scene s = bar();
  Camera o = looking_down();
  o.projection = Projection::Orthographic;
  const Camera c = fitted_camera(o, s, 1.5, 0.8);
  const ImageExtent p = project(c, s, 1.5);
  EXPECT_NEAR(std::max({-p.x_lo, p.x_hi, -p.y_lo, p.y_hi}), 0.8, 1e-9);
  EXPECT_NEAR(p.x_lo + p.x_hi, 0, 1e-9);  // exact: the projection does not depend on depth
  EXPECT_NEAR(p.y_lo + p.y_hi, 0, 1e-9);
}

TEST(FittedCamera, AnEmptySceneKeepsTheCamera) {
  const Camera c = fitted_camera(looking_down(), Scene{}, 1.0);
  EXPECT_EQ(c.eye, looking_down().eye);
  EXPECT_EQ(c.target, looking_down().target);
}

}  // namespace
}  // namespace cs::geom
