#include "cs/geom/view_fit.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {
namespace {

// Calls f(p) for every point that outlines what the scene draws.
template <class F>
void for_each_point(const Scene& scene, F&& f) {
  const auto corners = [&](const Bounds& b) {
    if (!(b.lo.x <= b.hi.x)) return;
    for (int i = 0; i < 8; ++i) f(Vec3{i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z});
  };
  for (const auto& s : scene.surfaces) corners(s->bounds());
  for (const auto& v : scene.volumes) corners(v.volume->bounds());
  for (const auto& m : scene.meshes)
    for (const glm::vec3& p : m.positions) f(Vec3(p));
  for (const auto& c : scene.curves)
    for (const Vec3& p : c) f(p);
  for (const auto& l : scene.lines)
    for (const Vec3& p : l.points) f(p);
}

}  // namespace

Camera fitted_camera(const Camera& c, const Scene& scene, double aspect, double fill) {
  const Vec3 forward = glm::normalize(c.target - c.eye);
  const Vec3 right = glm::normalize(glm::cross(forward, c.up));
  // A camera that cannot see (a zero field of view, eye on target) is left for
  // render::validate to name.
  const bool ortho = c.projection == Projection::Orthographic;
  if (!std::isfinite(right.x) || !(aspect > 0) || !(fill > 0) || (!ortho && !(c.fov_y > 0 && c.fov_y < 3.14159)))
    return c;
  const Vec3 up = glm::cross(right, forward);
  const double tan_y = std::tan(0.5 * c.fov_y), tan_x = aspect * tan_y;

  // The points' extent in the image (x and y over depth; orthographic: in the target's
  // plane) from a camera at `target` and `distance`, and the distance at which every point
  // lies within `fill` of the image's half-width and half-height and in front of the eye.
  struct Extent {
    double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY, need = 0;
    double x_lo_depth = 1, x_hi_depth = 1, y_lo_depth = 1, y_hi_depth = 1;  // of the extreme points
    bool any = false;
  };
  const auto measure = [&](const Vec3& target, double distance) {
    Extent e;
    for_each_point(scene, [&](const Vec3& p) {
      const Vec3 q = p - target;
      const double x = glm::dot(q, right), y = glm::dot(q, up), z = glm::dot(q, forward);
      if (!std::isfinite(x + y + z)) return;
      e.any = true;
      const double depth = ortho ? 1.0 : std::max(distance + z, 1e-9 * distance);
      if (x / depth < e.x_lo) e.x_lo = x / depth, e.x_lo_depth = depth;
      if (x / depth > e.x_hi) e.x_hi = x / depth, e.x_hi_depth = depth;
      if (y / depth < e.y_lo) e.y_lo = y / depth, e.y_lo_depth = depth;
      if (y / depth > e.y_hi) e.y_hi = y / depth, e.y_hi_depth = depth;
      e.need = std::max({e.need, std::abs(x) / (fill * tan_x) - z, std::abs(y) / (fill * tan_y) - z, 1e-3 * std::abs(z) - z});
    });
    return e;
  };

  Camera out = c;
  double distance = glm::length(c.target - c.eye);
  // Under perspective the centre and the distance depend on each other: rounds of centring
  // the projected extent, then moving to the distance that holds every point, until the
  // centre is within 0.1% of the extent. A shift s sideways moves an extreme point's image
  // by s over its depth, so s = (hi + lo) / (1 / depth_hi + 1 / depth_lo) centres the two.
  for (int round = 0; round < (ortho ? 1 : 12); ++round) {
    const Extent e = measure(out.target, distance);
    if (!e.any) return c;
    if (ortho) {
      out.target += 0.5 * (e.x_lo + e.x_hi) * right + 0.5 * (e.y_lo + e.y_hi) * up;
      out.view_height = std::max({e.y_hi - e.y_lo, (e.x_hi - e.x_lo) / aspect, 1e-12}) / fill;
      break;
    }
    const bool centred = std::abs(e.x_lo + e.x_hi) <= 1e-3 * (e.x_hi - e.x_lo) &&
                         std::abs(e.y_lo + e.y_hi) <= 1e-3 * (e.y_hi - e.y_lo);
    if (round > 0 && centred) break;
    out.target += (e.x_lo + e.x_hi) / (1 / e.x_hi_depth + 1 / e.x_lo_depth) * right +
                  (e.y_lo + e.y_hi) / (1 / e.y_hi_depth + 1 / e.y_lo_depth) * up;
    distance = std::max(measure(out.target, distance).need, 1e-9);
  }
  out.eye = out.target - distance * forward;
  return out;
}

}  // namespace cs::geom
