#pragma once
// Rays and the hits that analytic surfaces report. World space, double precision.
#include <limits>

#include <cs/core/math.h>

namespace cs::geom {

using core::Vec3;

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit
  [[nodiscard]] Vec3 at(double t) const { return origin + t * direction; }
};

struct SurfaceHit {
  double t = std::numeric_limits<double>::infinity();  // ray parameter of the hit
  Vec3 normal{0, 0, 1};  // unit shading normal (analytic), not yet turned to the viewer
};

// Axis-aligned box.
struct Bounds {
  Vec3 lo{0}, hi{0};
  [[nodiscard]] Vec3 centre() const { return 0.5 * (lo + hi); }
  [[nodiscard]] double radius() const;  // half the diagonal
};

// Entry and exit parameters of a ray through a box; false if it misses within [t0, t1].
bool clip_to_bounds(const Ray& ray, const Bounds& box, double& t0, double& t1);

}  // namespace cs::geom
