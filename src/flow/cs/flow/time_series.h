#pragma once
// An unsteady field sampled at a series of times (a .pvd collection or numbered files):
// linear in time between the two steps around t, held constant outside the range (callers
// keep pathlines inside time_range()). Every step must share the first one's domain.
#include <memory>
#include <vector>

#include "cs/flow/vector_field.h"

namespace cs::flow {

class TimeSeriesField final : public VectorField {
 public:
  struct Step {
    double time;
    std::shared_ptr<const VectorField> field;
  };
  // At least 2 steps at strictly increasing times (std::invalid_argument otherwise).
  TimeSeriesField(std::vector<Step> steps, std::string name);
  [[nodiscard]] std::optional<Vec3> at(const Vec3& p, double t) const override;
  [[nodiscard]] geom::Bounds domain() const override { return steps_.front().field->domain(); }
  [[nodiscard]] bool steady() const override { return false; }
  [[nodiscard]] std::optional<std::pair<double, double>> time_range() const override;
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::size_t size() const { return steps_.size(); }

 private:
  std::vector<Step> steps_;
  std::string name_;
};

}  // namespace cs::flow
