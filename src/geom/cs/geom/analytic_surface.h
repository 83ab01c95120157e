#pragma once
// A surface whose intersection and normal are computed exactly from its equations, so
// renderings of it carry no tessellation error.
#include <optional>

#include "cs/geom/ray.h"

namespace cs::geom {

class AnalyticSurface {
 public:
  virtual ~AnalyticSurface() = default;
  // The nearest hit with t in (t_min, t_max), or nullopt.
  [[nodiscard]] virtual std::optional<SurfaceHit> intersect(const Ray& ray, double t_min,
                                                            double t_max) const = 0;
  [[nodiscard]] virtual Bounds bounds() const = 0;
};

}  // namespace cs::geom
