#pragma once
// Unit tangents at the points of a polyline: central differences inside, one-sided at the
// ends, zero where neighbouring points coincide. Both renderers draw curves with these.
#include <vector>

#include "cs/geom/ray.h"

namespace cs::geom {

[[nodiscard]] std::vector<Vec3> polyline_tangents(const std::vector<Vec3>& points);

}  // namespace cs::geom
