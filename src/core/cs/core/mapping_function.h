#pragma once
// The mapping function of Eq. 3: g(alpha) = sum_{i=0..imax} w_i p(alpha - i * spacing).
#include <optional>
#include <vector>

#include "cs/core/math.h"
#include "cs/core/profile.h"

namespace cs::core {

struct MappingFunction {
  Profile profile;              // shape and width (radians) of every maximum
  double spacing = radians(10); // dAlpha, radians, > 0
  std::optional<int> imax;      // last index; default floor(pi / spacing)
  std::vector<double> weights;  // w_i, repeated cyclically; empty: all 1
  std::vector<Rgb> colours;     // colour of maximum i, repeated cyclically; empty: white
  Rgb gap{0, 0, 0};             // colour where no maximum is (black; grey for "grey gaps")

  // Index of the last maximum: imax if given, else floor(pi / spacing).
  [[nodiscard]] int last_index() const;
  [[nodiscard]] double weight(int i) const;
  [[nodiscard]] Rgb colour(int i) const;

  bool operator==(const MappingFunction&) const = default;
};

// Both values of the mapping function at one argument.
struct MappingValue {
  double sum = 0;  // g(alpha) = sum w_i p(alpha - i dAlpha): raw, not clamped
  Rgb rgb{0};      // gap + sum w_i p(alpha - i dAlpha) (colour_i - gap): the pattern's colour
};

// g at alpha (radians). Exact: every maximum whose support reaches alpha is summed.
[[nodiscard]] MappingValue evaluate(const MappingFunction& g, double alpha);

// Level l of the anti-aliasing hierarchy (spec section 4): spacing 2^l times, imax
// scaled to match, prototype width `width`, and maximum i of level l taking the weight
// and colour of maximum i * 2^l of level 0, so the maxima that survive keep their colour.
[[nodiscard]] MappingFunction hierarchy_level(const MappingFunction& g, int level, double width);

// The explicitly constructed level lambda >= 0 (spec section 4): the levels floor(lambda)
// and floor(lambda) + 1 blended linearly, both with prototype width w0 * 2^lambda.
[[nodiscard]] MappingValue evaluate_at_level(const MappingFunction& g, double alpha, double lambda);

// The coarsest useful level: the first whose spacing reaches pi (one maximum left).
[[nodiscard]] int max_level(const MappingFunction& g);

}  // namespace cs::core
