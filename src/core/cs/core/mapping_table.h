#pragma once
// Precomputed tables of a mapping function (spec sections 4 and 5): a 1D table over
// alpha in [0, pi], and the 2D anti-aliasing table over (alpha, level lambda).
// Both store the raw sum and the pattern colour and interpolate linearly, as a
// GPU texture with linear filtering would.
#include <vector>

#include "cs/core/mapping_function.h"

namespace cs::core {

// One texel: the raw sum g and the colour (see MappingValue).
struct MappingTexel {
  float sum = 0;
  float r = 0, g = 0, b = 0;
};

class MappingTable1D {
 public:
  // `samples` >= 2 texels, texel k at alpha = k * pi / (samples - 1).
  MappingTable1D(const MappingFunction& g, int samples);
  // Linear interpolation; alpha is clamped to [0, pi].
  [[nodiscard]] MappingValue lookup(double alpha) const;
  [[nodiscard]] int samples() const { return static_cast<int>(texels_.size()); }
  [[nodiscard]] const std::vector<MappingTexel>& texels() const { return texels_; }

 private:
  std::vector<MappingTexel> texels_;
};

class MappingTable2D {
 public:
  // `alpha_samples` texels over [0, pi]; levels 0 .. max_level(g) sampled with
  // `rows_per_level` rows per octave (explicit non-integer levels between).
  MappingTable2D(const MappingFunction& g, int alpha_samples, int rows_per_level);
  // Bilinear interpolation; lambda is clamped to [0, max_level].
  [[nodiscard]] MappingValue lookup(double alpha, double lambda) const;
  [[nodiscard]] int alpha_samples() const { return alpha_samples_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] int rows_per_level() const { return rows_per_level_; }
  [[nodiscard]] double max_lambda() const { return max_lambda_; }
  // Row-major, rows_ x alpha_samples_, row 0 is level 0.
  [[nodiscard]] const std::vector<MappingTexel>& texels() const { return texels_; }

 private:
  int alpha_samples_, rows_per_level_, rows_;
  double max_lambda_;
  std::vector<MappingTexel> texels_;
};

// Rows per level of the 2D tables the renderers build: fine enough that bilinear lookup in
// lambda stays within the bound the tests state.
inline constexpr int kTableRowsPerLevel = 16;
// The most entries a weight or colour list may have (the GL backend keeps them in a texture).
inline constexpr int kMaxListLength = 4096;

// Sample count for a 1D table that resolves the prototype: at least 16 texels per
// prototype width, at least 1024 and at most 65536.
[[nodiscard]] int recommended_samples(const MappingFunction& g);

// The level of the hierarchy for a pixel whose alpha changes by `alpha_per_pixel`
// (radians per pixel: the length of its screen-space gradient): 0 while the maxima are at least
// `min_spacing_px` pixels apart, then one level per halving of that distance, at most
// max_level(g). lambda = clamp(log2(alpha_per_pixel * min_spacing_px / spacing), 0, max).
[[nodiscard]] double level_from_rate(const MappingFunction& g, double alpha_per_pixel,
                                     double min_spacing_px);

}  // namespace cs::core
