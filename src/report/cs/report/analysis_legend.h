#pragma once
// The key of a curvature or draft map (render --legend): a colour bar with the range's
// values and units, or the draft classes' colours with their angles (drawn by legend.h).
#include <optional>
#include <utility>
#include <vector>

#include <cs/core/analysis.h>

#include "cs/report/legend.h"

namespace cs::report {

// The legend of `p`; `range` is the curvature map's colour range. None when the map is off
// or has no range to show.
[[nodiscard]] std::optional<Legend> analysis_legend(const core::AnalysisParams& p,
                                                    const std::optional<std::pair<double, double>>& range);

}  // namespace cs::report
