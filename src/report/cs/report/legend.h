#pragma once
// The keys drawn into a picture for a report (render --legend): colour bars (a quantity,
// its units, the values at the ends) and keys (a colour per meaning), stacked top-down at
// the image's right on dark panels. One facility for every map: the curvature and draft
// maps, field lines coloured by speed or time, CAD edges coloured by continuity.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <cs/core/analysis.h>
#include <cs/core/math.h>
#include <cs/geom/scene.h>

namespace cs::report {

struct ColourBar {
  std::string title, units;
  double lo = 0, hi = 1;                    // the values at the bar's bottom and top
  std::function<core::Rgb(double)> colour;  // the picture's colour of a value
  bool zero_tick = false;                   // a tick at 0 where it lies well inside
  std::string note;                         // lines under the bar (how to read the picture), '\n' between
};

struct Key {
  std::string heading;
  std::vector<std::pair<std::string, core::Rgb>> rows;  // meaning, colour
};

using Legend = std::variant<ColourBar, Key>;

// The smallest image a legend is drawn into.
inline constexpr int kLegendMinWidth = 200, kLegendMinHeight = 150;

// Draws `legends` into `rgb` (width * height * 3, row 0 at the top), the first at the top
// right, each below the one before. False if the image is under the minimum or a legend
// did not fit below the others (it is left out; those that fit, later ones too, are drawn). `alpha` (width * height, an
// image over a transparent background) is set to 1 under the panels.
bool draw_legends(int width, int height, std::vector<float>& rgb, const std::vector<Legend>& legends,
                  std::vector<float>* alpha = nullptr);

// The legends of a picture of `scene`: the curvature or draft map's (analysis_legend.h;
// `range` is the frame's analysis range), the curves' colour bar (Scene::curve_key) and the
// lines' key (Scene::line_key), in that order; those that are unset left out.
[[nodiscard]] std::vector<Legend> scene_legends(const geom::Scene& scene, const core::AnalysisParams& analysis,
                                                const std::optional<std::pair<double, double>>& range);

// Why a legend was asked for in vain (a map, coloured lines or edges by continuity are
// needed), or empty.
[[nodiscard]] std::string legend_problem(const geom::Scene& scene, const core::AnalysisParams& analysis);

}  // namespace cs::report
