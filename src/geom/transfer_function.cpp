#include "cs/geom/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cs::geom {

TransferFunction::TransferFunction(std::vector<TransferPoint> points, double lo, double hi)
    : points_(std::move(points)), lo_(lo), hi_(hi) {
  if (points_.size() < 2) throw std::invalid_argument("a transfer function needs at least two points");
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("a transfer function's window needs lo < hi");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const TransferPoint& p = points_[i];
    if (!(p.at >= 0 && p.at <= 1) || (i > 0 && !(p.at > points_[i - 1].at)))
      throw std::invalid_argument("transfer function positions must increase within [0, 1]");
    if (!(p.opacity >= 0 && p.opacity <= 1)) throw std::invalid_argument("transfer function opacities must lie in [0, 1]");
    for (int c = 0; c < 3; ++c)
      if (!(p.rgb[c] >= 0 && p.rgb[c] <= 1)) throw std::invalid_argument("transfer function colours must lie in [0, 1]");
  }
}

std::vector<std::string> TransferFunction::preset_names() { return {"grey", "bone", "hot"}; }

std::optional<TransferFunction> TransferFunction::preset(const std::string& name, double lo, double hi) {
  if (name == "grey") return TransferFunction({{0, {0, 0, 0}, 0}, {1, {1, 1, 1}, 0.3}}, lo, hi);
  if (name == "bone")
    return TransferFunction({{0, {0, 0, 0}, 0}, {0.45, {0.6, 0.3, 0.2}, 0}, {0.6, {0.95, 0.9, 0.8}, 0.6}, {1, {1, 1, 0.95}, 0.95}},
                            lo, hi);
  if (name == "hot")
    return TransferFunction({{0, {0, 0, 0}, 0}, {0.35, {0.8, 0.1, 0}, 0.05}, {0.7, {1, 0.8, 0}, 0.2}, {1, {1, 1, 1}, 0.5}}, lo, hi);
  return std::nullopt;
}

TransferFunction::Sample TransferFunction::at(double value) const {
  const double x = std::clamp((value - lo_) / (hi_ - lo_), 0.0, 1.0);
  if (!(x == x)) return {points_.front().rgb, points_.front().opacity};
  if (x <= points_.front().at) return {points_.front().rgb, points_.front().opacity};
  for (std::size_t i = 1; i < points_.size(); ++i)
    if (x <= points_[i].at) {
      const TransferPoint &a = points_[i - 1], &b = points_[i];
      const double w = (x - a.at) / (b.at - a.at);
      return {(1 - w) * a.rgb + w * b.rgb, (1 - w) * a.opacity + w * b.opacity};
    }
  return {points_.back().rgb, points_.back().opacity};
}

double TransferFunction::max_opacity(double lo, double hi) const {
  // Piecewise linear: the maximum is at an end or at a control point between them.
  double m = std::max(at(lo).opacity, at(hi).opacity);
  const double a = (lo - lo_) / (hi_ - lo_), b = (hi - lo_) / (hi_ - lo_);
  for (const TransferPoint& p : points_)
    if (p.at >= a && p.at <= b) m = std::max(m, p.opacity);
  return m;
}

}  // namespace cs::geom
