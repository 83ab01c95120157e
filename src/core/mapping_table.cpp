#include "cs/core/mapping_table.h"

#include <cmath>

namespace cs::core {
namespace {

MappingTexel to_texel(const MappingValue& v) {
  return {static_cast<float>(v.sum), static_cast<float>(v.rgb.r), static_cast<float>(v.rgb.g),
          static_cast<float>(v.rgb.b)};
}

MappingValue lerp(const MappingTexel& a, const MappingTexel& b, double t) {
  const auto mix = [t](float x, float y) { return x + t * (static_cast<double>(y) - x); };
  return {mix(a.sum, b.sum), Rgb{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)}};
}

MappingValue add(const MappingValue& a, const MappingValue& b, double t) {
  return {a.sum + t * (b.sum - a.sum), a.rgb + t * (b.rgb - a.rgb)};
}

// Texel coordinate of alpha: integer part and fraction.
std::pair<int, double> texel_position(double alpha, int samples) {
  const double x = std::clamp(alpha, 0.0, kPi) / kPi * (samples - 1);
  const int k = std::min(static_cast<int>(x), samples - 2);
  return {k, x - k};
}

}  // namespace

MappingTable1D::MappingTable1D(const MappingFunction& g, int samples) {
  samples = std::max(samples, 2);
  texels_.resize(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k)
    texels_[k] = to_texel(evaluate(g, k * kPi / (samples - 1)));
}

MappingValue MappingTable1D::lookup(double alpha) const {
  const auto [k, t] = texel_position(alpha, samples());
  return lerp(texels_[k], texels_[k + 1], t);
}

MappingTable2D::MappingTable2D(const MappingFunction& g, int alpha_samples, int rows_per_level)
    : alpha_samples_(std::max(alpha_samples, 2)),
      rows_per_level_(std::max(rows_per_level, 1)),
      max_lambda_(max_level(g)) {
  rows_ = static_cast<int>(max_lambda_) * rows_per_level_ + 1;
  texels_.resize(static_cast<std::size_t>(rows_) * alpha_samples_);
  for (int row = 0; row < rows_; ++row) {
    const double lambda = static_cast<double>(row) / rows_per_level_;
    for (int k = 0; k < alpha_samples_; ++k)
      texels_[static_cast<std::size_t>(row) * alpha_samples_ + k] =
          to_texel(evaluate_at_level(g, k * kPi / (alpha_samples_ - 1), lambda));
  }
}

MappingValue MappingTable2D::lookup(double alpha, double lambda) const {
  const auto position = texel_position(alpha, alpha_samples_);
  const int k = position.first;
  const double t = position.second;
  const double y = std::clamp(lambda, 0.0, max_lambda_) * rows_per_level_;
  const int row = std::min(static_cast<int>(y), std::max(rows_ - 2, 0));
  const double s = rows_ > 1 ? y - row : 0.0;
  const auto at = [&](int r) {
    const std::size_t base = static_cast<std::size_t>(std::min(r, rows_ - 1)) * alpha_samples_;
    return lerp(texels_[base + k], texels_[base + k + 1], t);
  };
  return add(at(row), at(row + 1), s);
}

int recommended_samples(const MappingFunction& g) {
  const double per_width = 16.0;
  const double n = per_width * kPi / g.profile.width + 1.0;
  return static_cast<int>(std::clamp(n, 1024.0, 65536.0));
}

double level_from_rate(const MappingFunction& g, double alpha_per_pixel, double min_spacing_px) {
  if (!(alpha_per_pixel > 0.0)) return 0.0;
  // Maxima at least min_spacing_px apart (most pixels): level 0 without the two log2s (the
  // clamp below would give 0 too).
  const double crowding = alpha_per_pixel * min_spacing_px / g.spacing;
  if (crowding <= 1.0) return 0.0;
  const double lambda = std::log2(crowding);
  return std::clamp(lambda, 0.0, static_cast<double>(max_level(g)));
}

}  // namespace cs::core
