#pragma once
// Small numeric helpers shared by the shading model.
#include <algorithm>
#include <numbers>

#include <glm/vec3.hpp>

namespace cs::core {

using Vec3 = glm::dvec3;
using Rgb = glm::dvec3;  // linear display values, nominally in [0, 1]

inline constexpr double kPi = std::numbers::pi;

constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }
constexpr double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace cs::core
