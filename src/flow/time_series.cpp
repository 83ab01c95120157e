#include "cs/flow/time_series.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace cs::flow {

TimeSeriesField::TimeSeriesField(std::vector<Step> steps, std::string name) : steps_(std::move(steps)), name_(std::move(name)) {
  if (steps_.size() < 2)
    throw std::invalid_argument(name_ + ": a time series needs at least 2 steps, it has " + std::to_string(steps_.size()));
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (!steps_[i].field || !std::isfinite(steps_[i].time)) throw std::invalid_argument(name_ + ": a step without a field or time");
    if (i > 0 && !(steps_[i].time > steps_[i - 1].time))
      throw std::invalid_argument(name_ + ": the times must increase strictly (step " + std::to_string(i) + ")");
    const geom::Bounds a = steps_[i].field->domain(), b = steps_.front().field->domain();
    if (glm::length(a.lo - b.lo) + glm::length(a.hi - b.hi) > 1e-9 * (1 + glm::length(b.hi - b.lo)))
      throw std::invalid_argument(name_ + ": step " + std::to_string(i) + " covers another domain than the first");
  }
}

std::optional<std::pair<double, double>> TimeSeriesField::time_range() const {
  return std::pair{steps_.front().time, steps_.back().time};
}

std::optional<Vec3> TimeSeriesField::at(const Vec3& p, double t) const {
  const double tc = std::clamp(t, steps_.front().time, steps_.back().time);
  const auto above = std::upper_bound(steps_.begin(), steps_.end(), tc, [](double x, const Step& s) { return x < s.time; });
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(above - steps_.begin()), 1, steps_.size() - 1);
  const Step& a = steps_[i - 1];
  const Step& b = steps_[i];
  const auto va = a.field->at(p, a.time);
  const auto vb = b.field->at(p, b.time);
  if (!va || !vb) return std::nullopt;
  const double w = (tc - a.time) / (b.time - a.time);
  return (1 - w) * *va + w * *vb;
}

}  // namespace cs::flow
