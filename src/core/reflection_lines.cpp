#include "cs/core/reflection_lines.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace cs::core {

std::optional<double> reflection_line_cosine(const Vec3& normal, const Vec3& to_viewer, const Vec3& up,
                                             bool vertical) {
  return tube_angle_cosine(2.0 * glm::dot(normal, to_viewer) * normal - to_viewer, to_viewer, up, vertical);
}

std::optional<double> tube_angle_cosine(const Vec3& r, const Vec3& to_viewer, const Vec3& up, bool vertical) {
  const Vec3 across = glm::cross(up, to_viewer);  // the image's right at this point
  const double across_length = glm::length(across);
  if (!(across_length > 1e-12)) return std::nullopt;
  const Vec3 right = across / across_length;
  // With A the tube axis and M the direction the angle is measured from (both unit and
  // perpendicular), the cosine is (R.M) / |R - (R.A) A|.
  const Vec3 axis = vertical ? up : right, from = vertical ? right : up;
  const double along = glm::dot(r, axis);
  const double rest = glm::length(r - along * axis);  // not sqrt(1 - along^2): exact at 0
  if (!(rest > 1e-12)) return std::nullopt;
  return std::clamp(glm::dot(r, from) / rest, -1.0, 1.0);
}

namespace {
// The normal of a curve that faces the viewer most: in the plane of V and T.
std::optional<Vec3> curve_normal(const Vec3& tangent, const Vec3& to_viewer) {
  const Vec3 n = to_viewer - glm::dot(to_viewer, tangent) * tangent;
  const double length = glm::length(n);
  if (!(length > 1e-12)) return std::nullopt;
  return n / length;
}
}  // namespace

std::optional<double> curve_reflection_line_cosine(const Vec3& tangent, const Vec3& to_viewer, const Vec3& up,
                                                   bool vertical) {
  const auto n = curve_normal(tangent, to_viewer);
  return n ? reflection_line_cosine(*n, to_viewer, up, vertical) : std::nullopt;
}

std::optional<double> curve_normal_tube_cosine(const Vec3& tangent, const Vec3& to_viewer, const Vec3& up,
                                               bool vertical) {
  const auto n = curve_normal(tangent, to_viewer);
  return n ? tube_angle_cosine(*n, to_viewer, up, vertical) : std::nullopt;
}

}  // namespace cs::core
