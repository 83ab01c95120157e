#pragma once
// The key of a curvature or draft map, drawn into its image (render --legend): a colour bar
// with the range's values and units, or the draft classes' colours with their angles.
#include <optional>
#include <utility>
#include <vector>

#include <cs/core/analysis.h>

namespace cs::report {

// The smallest image a legend is drawn into.
inline constexpr int kLegendMinWidth = 200, kLegendMinHeight = 150;

// Draws the key of `p` into the right of `rgb` (width * height * 3, row 0 at the top), on a
// dark panel; `range` is the curvature map's colour range. False (nothing drawn) if the
// image is smaller than the minimum or the map has no range to show. `alpha` (width *
// height, an image over a transparent background) is set to 1 under the legend's panel.
bool draw_analysis_legend(int width, int height, std::vector<float>& rgb, const core::AnalysisParams& p,
                          const std::optional<std::pair<double, double>>& range, std::vector<float>* alpha = nullptr);

}  // namespace cs::report
