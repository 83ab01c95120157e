#pragma once
// Vector fields for flow visualisation: velocity at a point and time, and where it is
// defined. Steady fields ignore the time.
#include <optional>
#include <string>
#include <utility>

#include <cs/core/math.h>
#include <cs/geom/ray.h>

namespace cs::flow {

using core::Vec3;

class VectorField {
 public:
  virtual ~VectorField() = default;
  // The velocity at p and time t; nullopt outside the domain or where the field is masked
  // or not finite (a line ends there).
  [[nodiscard]] virtual std::optional<Vec3> at(const Vec3& p, double t) const = 0;
  [[nodiscard]] virtual geom::Bounds domain() const = 0;
  [[nodiscard]] virtual bool steady() const { return true; }
  // The times a sampled unsteady field covers (a time series); nullopt: any time.
  [[nodiscard]] virtual std::optional<std::pair<double, double>> time_range() const { return std::nullopt; }
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace cs::flow
