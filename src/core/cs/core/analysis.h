#pragma once
// Surface analyses drawn instead of the stripes (CAD users' curvature and draft maps): what
// is shown, its colour range, and the colours. The renderers compute the quantity per pixel
// (core/curvature.h) and colour it here, so both backends and the legend agree.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cs/core/curvature.h"

namespace cs::core {

enum class AnalysisKind { None, Curvature, Draft };

struct AnalysisParams {
  AnalysisKind kind = AnalysisKind::None;
  CurvatureQuantity quantity = CurvatureQuantity::Mean;
  std::optional<Vec3> pull;         // world, any length > 0; empty: the image's up
  double draft_angle = radians(3);  // the draft a face needs, radians in (0, pi/2)
  // The values mapped to the ends of the colour map; empty: automatic (percentiles of the
  // image's values, symmetric about 0 for signed quantities).
  std::optional<std::pair<double, double>> range;
  double percentile_lo = 2, percentile_hi = 98;  // the automatic range, percent
};

// Empty if the parameters can be used, else one line naming the first bad value.
[[nodiscard]] std::string validate(const AnalysisParams& p);

// The automatic colour range of `values` (non-finite ones ignored): the two percentiles
// (linear between order statistics, as numpy's default), made symmetric about 0 for signed
// quantities (a flat region stays neutral), widened where they coincide. The shape index
// keeps its whole scale, [-1, 1].
[[nodiscard]] std::pair<double, double> automatic_range(std::vector<double> values, const AnalysisParams& p);

// The colour of an analysed point: for curvature the value through Moreland's cool-warm
// map (signed quantities: blue below, grey at the middle of the range, red above) or
// viridis (radius, curvedness) over `range`, clamped at its ends; for draft the class of
// the angle (radians) against p.draft_angle. kNoValue where the value is NaN (no curvature
// there: a pole, a surface without derivatives).
[[nodiscard]] Rgb analysis_colour(double value, std::pair<double, double> range, const AnalysisParams& p);
[[nodiscard]] Rgb draft_colour(DraftClass c);
inline constexpr Rgb kNoValue{0.3, 0.3, 0.3};

// Light on an analysis map: enough diffuse shading to read the shape, never so dark that
// the colour cannot be read: 0.55 + 0.45 max(0, N.L).
[[nodiscard]] double analysis_shade(double n_dot_l);

[[nodiscard]] std::string to_string(AnalysisKind k);  // "none", "curvature", "draft"

}  // namespace cs::core
