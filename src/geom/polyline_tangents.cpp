#include "cs/geom/polyline_tangents.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace cs::geom {

std::vector<Vec3> polyline_tangents(const std::vector<Vec3>& c) {
  std::vector<Vec3> t(c.size(), Vec3{0});
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3 d = c[std::min(i + 1, c.size() - 1)] - c[i > 0 ? i - 1 : 0];
    const double len = glm::length(d);
    t[i] = len > 0 ? d / len : Vec3{0};
  }
  return t;
}

}  // namespace cs::geom
