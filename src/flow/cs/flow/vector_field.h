#pragma once
// Vector fields for flow visualisation: velocity at a point and time, and where it is
// defined. Steady fields ignore the time.
#include <optional>
#include <string>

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
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace cs::flow
