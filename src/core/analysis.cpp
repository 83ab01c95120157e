#include "cs/core/analysis.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "cs/core/colour_map.h"

namespace cs::core {
namespace {

// The q-th percentile (0..100) of sorted-in-place values, linear between order statistics.
double percentile(std::vector<double>& v, double q) {
  const double rank = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(below), v.end());
  const double lo = v[below];
  if (below + 1 >= v.size()) return lo;
  const double hi = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(below) + 1, v.end());
  return lo + (rank - static_cast<double>(below)) * (hi - lo);
}

}  // namespace

std::string validate(const AnalysisParams& p) {
  // Every field, whatever the kind: the draft channel takes the pull without a map.
  if (p.pull && !(glm::length(*p.pull) > 0 && std::isfinite(glm::length(*p.pull))))
    return "--pull: the pull direction must be a finite, non-zero vector";
  if (!(p.draft_angle > 0 && p.draft_angle < kPi / 2))
    return "--draft-angle: must be above 0 and below 90 degrees";
  if (p.range && !(std::isfinite(p.range->first) && std::isfinite(p.range->second) && p.range->first < p.range->second))
    return "--range: expected LO,HI with LO < HI, both finite";
  if (!(p.percentile_lo >= 0 && p.percentile_lo < p.percentile_hi && p.percentile_hi <= 100))
    return "--percentiles: expected LO,HI with 0 <= LO < HI <= 100";
  return {};
}

std::pair<double, double> automatic_range(std::vector<double> values, const AnalysisParams& p) {
  if (p.quantity == CurvatureQuantity::ShapeIndex) return {-1, 1};  // an absolute scale
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return {-1, 1};
  double lo = percentile(values, p.percentile_lo), hi = percentile(values, p.percentile_hi);
  if (is_signed(p.quantity)) {
    const double extent = std::max(std::abs(lo), std::abs(hi));
    lo = -extent, hi = extent;
  }
  if (!(hi > lo)) {
    const double half = lo == 0 ? 1.0 : 0.5 * std::abs(lo);
    const double centre = lo;
    lo = centre - half, hi = centre + half;
  }
  return {lo, hi};
}

Rgb draft_colour(DraftClass c) {
  switch (c) {
    case DraftClass::Positive: return {0.20, 0.62, 0.25};   // green: releases along the pull
    case DraftClass::Negative: return {0.80, 0.16, 0.14};   // red: undercut against the pull
    case DraftClass::InBetween: return {0.95, 0.78, 0.20};  // yellow: less draft than asked for
    case DraftClass::Vertical: return {0.20, 0.40, 0.90};   // blue: parallel to the pull
  }
  return kNoValue;
}

Rgb analysis_colour(double value, std::pair<double, double> range, const AnalysisParams& p) {
  if (std::isnan(value)) return kNoValue;
  if (p.kind == AnalysisKind::Draft) return draft_colour(draft_class(value, p.draft_angle));
  static const ColourMap diverging = *ColourMap::named("cool-warm");
  static const ColourMap sequential = *ColourMap::named("viridis");
  const double t = (value - range.first) / (range.second - range.first);
  return (is_signed(p.quantity) ? diverging : sequential).at(std::isinf(value) ? (value > 0 ? 1.0 : 0.0) : t);
}

double analysis_shade(double n_dot_l) { return 0.55 + 0.45 * std::max(0.0, n_dot_l); }

std::string to_string(AnalysisKind k) {
  switch (k) {
    case AnalysisKind::None: return "none";
    case AnalysisKind::Curvature: return "curvature";
    case AnalysisKind::Draft: return "draft";
  }
  return "?";
}

}  // namespace cs::core
